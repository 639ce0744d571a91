# Job J1 of the cognitive-layer experiments (thesis section 2.7, Tables 2.1 and 2.2).
# Precedence reading: the i->j column of Table 2.2 lists SUCCESSORS (row 3 "1, 2": T3 before T1 and T2),
# as the printed schedule S_R = {[3, 4, 6], [1, 2]} confirms. Robot times printed "-" = robot incapable.
job:
  name: J1
  description: "Shapes, weights and USB packaging on the lab bench"
  cell: lab_ch2
  source: "thesis Tables 2.1, 2.2"
metrics:
  - {name: weight, type: average, max: 1.1}   # K_1,av: average weight lifted by the human, bound 1.1
shift:
  weight: {K0: 0.0, t_e: 0.0, t_m: 0.0}        # start of the work shift: K_1,0 = 0
tasks:
  - {id: 1, description: "Pick&Place square shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, area: 2}
  - {id: 2, description: "Pick&Place U shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, area: 2}
  - {id: 3, description: "Pick&Place circular shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, successors: [1, 2], area: 2}
  - {id: 4, description: "Pick&Place cross shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, successors: [1, 2], area: 2}
  - {id: 5, description: "Pick&Place weight.", robot: {cost: 0.5, time: 25}, human: {cost: 0.8, time: 10}, quality: {weight: 9}, area: 3}
  - {id: 6, description: "Pick&Place weight.", robot: {cost: 0.5, time: 25}, human: {cost: 0.8, time: 10}, quality: {weight: 9}, area: 3}
  - {id: 7, description: "Packaging USB key.", robot: {cost: 1000, capable: false}, human: {cost: 0.4, time: 25}, quality: {weight: 0}, area: 1}
  - {id: 8, description: "Packaging USB key.", robot: {cost: 1000, capable: false}, human: {cost: 0.4, time: 25}, quality: {weight: 0}, area: 1}
  - {id: 9, description: "Packaging USB key.", robot: {cost: 1000, capable: false}, human: {cost: 0.4, time: 25}, quality: {weight: 0}, area: 1}
