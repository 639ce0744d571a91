# RS4's voxel map as an OctoMap OcTree, with the fields of octomap_msgs/Octomap in its order (the same MD5 sum), so
# that a cell with octomap_msgs reads it as that type (octomap_msgs::binaryMsgToMap) and one without it decodes `data`
# with octomap::OcTree::readBinaryData. Frame: the cell frame.
Header header

# true: only free / occupied (OcTree::writeBinaryData); RS4 sends binary maps
bool binary

# the OcTree's class, OcTree::getTreeType() ("OcTree")
string id

# [m] the edge of the smallest voxels
float64 resolution

# OcTree::writeBinaryData's bytes
int8[] data
