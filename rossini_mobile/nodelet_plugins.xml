<library path="lib/librossini_mobile_nodelets">
  <class name="rossini_mobile/CbfNodelet" type="rossini_mobile::CbfNodelet" base_class_type="nodelet::Nodelet">
    <description>The CBF-QP controller of thesis 6.2 for a differential-drive mobile manipulator: follows the operator within R(t), keeps every link d_safe from him, orients the base, avoids singularities.</description>
  </class>
  <class name="rossini_mobile/PredictableNodelet" type="rossini_mobile::PredictableNodelet" base_class_type="nodelet::Nodelet">
    <description>The safe and predictable dynamic planner of thesis 6.1: plans q_i to q_f past the static obstacles, builds tubes of cubes of edge lambda_h around the control points' paths and solves problem (6.10) every cycle, so that the robot deviates inside its tubes and never exceeds the ISO/TS 15066 speed toward the operator.</description>
  </class>
</library>
