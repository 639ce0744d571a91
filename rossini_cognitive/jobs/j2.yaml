# Job J2 of the cognitive-layer experiments (thesis section 2.7, Tables 2.1 and 2.2): tasks 1-6 of J1.
# Precedence reading: Table 2.2's i->j column lists SUCCESSORS (see j1.yaml).
# The shift state below is the start of a shift; after J1 pass the state updateJQ produced
# (e.g. `assign j2.yaml --shift-state after_j1.yaml`).
job:
  name: J2
  description: "Shapes and weights on the lab bench"
  cell: lab_ch2
  source: "thesis Tables 2.1, 2.2"
metrics:
  - {name: weight, type: average, max: 1.1}
shift:
  weight: {K0: 0.0, t_e: 0.0, t_m: 0.0}
tasks:
  - {id: 1, description: "Pick&Place square shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, area: 2}
  - {id: 2, description: "Pick&Place U shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, area: 2}
  - {id: 3, description: "Pick&Place circular shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, successors: [1, 2], area: 2}
  - {id: 4, description: "Pick&Place cross shape.", robot: {cost: 0.1, time: 12}, human: {cost: 0.4, time: 15}, quality: {weight: 0}, successors: [1, 2], area: 2}
  - {id: 5, description: "Pick&Place weight.", robot: {cost: 0.5, time: 25}, human: {cost: 0.8, time: 10}, quality: {weight: 9}, area: 3}
  - {id: 6, description: "Pick&Place weight.", robot: {cost: 0.5, time: 25}, human: {cost: 0.8, time: 10}, quality: {weight: 9}, area: 3}
