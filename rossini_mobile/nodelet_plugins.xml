<library path="lib/librossini_mobile_nodelets">
  <class name="rossini_mobile/CbfNodelet" type="rossini_mobile::CbfNodelet" base_class_type="nodelet::Nodelet">
    <description>The CBF-QP controller of thesis 6.2 for a differential-drive mobile manipulator: follows the operator within R(t), keeps every link d_safe from him, orients the base, avoids singularities.</description>
  </class>
</library>
