# How the CBF-QP controller of thesis section 6.2 follows the operator, set at run time by the task (the
# experiment of section 6.2.5 switches it between its phases). rossini_mobile/CbfNodelet refuses a mode with an
# unknown centre or a weight that is not finite and > 0 (it keeps the previous mode and logs why).
uint8 CENTRE_FOLLOW_JOINT = 0   # the sphere of (6.22) is centred on the operator's follow joint (the wrist)
uint8 CENTRE_END_EFFECTOR = 1   # centred on the end effector when the mode starts (or the controller is switched
                                # back on), then moved with the follow joint: the operator guides the end effector
string name                     # the phase, for people and records (e.g. "approach", "pick")
uint8 centre
float64 base_weight             # [-] w_b of W in (6.34), on v and omega
float64 arm_weight              # [-] w_m, on every arm joint (w_m >> w_b: only the base moves)
bool orientation                # the base orientation CBF (6.28) on: the base keeps facing the operator (off while
                                # he guides the end effector: the point I is not to follow a sphere of a few cm)
