# rossini robot metadata for mpo500_ur10e (schema: see rossini_description/README.md).
# Joint position/velocity/effort limits live ONLY in the URDF; this file holds what the URDF cannot.
model: mpo500_ur10e
description: "UR10e arm on a Neobotix MPO-500-class omnidirectional (Mecanum) base (9 DoF: base x, y, yaw + 6 arm joints)"
urdf: urdf/mpo500_ur10e.urdf
root_link: odom
tip_link: tool0
kind: omni
control:
  rate: 500  # [Hz] UR10e at 500 Hz; the MPO-500 base itself is commanded at 50 Hz (thesis Sec. 6.1.4)
  interface: velocity
home: [0.0, 0.0, 0.0, 0.0, -1.57, 1.57, -1.57, -1.57, 0.0]  # [m, m, rad, rad...]
joints:  # every non-fixed joint of the chain odom -> tool0, in chain order
  - name: base_x_joint
    max_acceleration: 2.4  # base x [m/s^2]: Neobotix MPO-500 datasheet max acceleration
  - name: base_y_joint
    max_acceleration: 2.4  # base y [m/s^2]: same (holonomic)
  - name: base_yaw_joint
    max_acceleration: 4.58  # base yaw [rad/s^2]: DERIVED 2.4 m/s^2 / (0.250 + 0.274) m, not a datasheet value
  - name: shoulder_pan_joint
    max_acceleration: 6.28  # no public UR acceleration limit; thesis Table 4.3 value (6.28 rad/s^2)
  - name: shoulder_lift_joint
    max_acceleration: 6.28  # no public UR acceleration limit; thesis Table 4.3 value (6.28 rad/s^2)
  - name: elbow_joint
    max_acceleration: 6.28  # no public UR acceleration limit; thesis Table 4.3 value (6.28 rad/s^2)
  - name: wrist_1_joint
    max_acceleration: 6.28  # no public UR acceleration limit; thesis Table 4.3 value (6.28 rad/s^2)
  - name: wrist_2_joint
    max_acceleration: 6.28  # no public UR acceleration limit; thesis Table 4.3 value (6.28 rad/s^2)
  - name: wrist_3_joint
    max_acceleration: 6.28  # no public UR acceleration limit; thesis Table 4.3 value (6.28 rad/s^2)
base:
  max_linear_velocity: 0.9  # [m/s] Neobotix MPO-500 datasheet max speed
  max_angular_velocity: 1.72  # [rad/s] DERIVED 0.9 m/s / (0.250 + 0.274) m (Mecanum wheel-speed bound); Neobotix nav default is 0.8
  max_linear_acceleration: 2.4  # [m/s^2] Neobotix MPO-500 datasheet max acceleration
  command_rate: 50  # [Hz] the base takes a velocity command every 20 ms (thesis Sec. 6.1.4); the arm at control.rate
sources:
  - "Neobotix, MPO-500 'Mechanical Properties' (https://www.neobotix-docs.de/hardware/en/platforms/mpo-500/mechanical.html): max speed 0.9 m/s, max acceleration 2.4 m/s^2, wheel axes +-0.250 m, track 0.548 m"
  - "Thesis (Pupa), Sec. 6.1.4: UR10e on a Neobotix MPO-500, UR10e 500 Hz, MPO-500 50 Hz"
  - "Thesis (Pupa), Table 4.3 (Sec. 4.3.1) 'Lab Planning Data Description': ddq_max = 6.28 rad/s^2 (UR-class, used for all UR10e joints)"
  - "Universal Robots, 'Parameters for calculations of kinematics and dynamics' (DH table UR10e), https://www.universal-robots.com/how-tos-and-faqs/faq/ur-faq/parameters-for-calculations-of-kinematics-and-dynamics-45257/"
  - "Universal Robots, e-Series User Manual UR10e v5.8: joint ranges +-360 deg, 120 deg/s (base, shoulder), 180 deg/s (elbow, wrists) -> in the URDF"
