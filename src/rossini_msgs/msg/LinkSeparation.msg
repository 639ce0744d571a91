# RS4's separation of one robot link (section 4.2.1, per link): the closest human voxel to the link's capsule grown
# by RS4's robot padding (the region RS4 labels robot). The execution layer turns each into an ISO/TS 15066 row.
string link                          # link name of the robot model
float64 distance                     # [m] from the closest human voxel centre to the padded capsule's surface; +inf: no human voxel
geometry_msgs/Point robot_point      # [m] the point of the padded capsule's surface closest to it, in `world`
geometry_msgs/Point human_point      # [m] that human voxel's centre, in `world`
geometry_msgs/Vector3 direction      # unit vector robot -> human at this link (the link's n_RH), in `world`; zero when undefined
