/// @file skeleton_adapter.h
/// A tracker that publishes a list of points, such as a geometry_msgs/PoseArray of the operator's markers or
/// rigid bodies, becomes a HumanSkeleton for the safety shells. Each entry is one joint of the human model, in a
/// fixed order. Velocities are finite differences of consecutive samples, as the skeleton carries none.
/// No roscpp; node `pose_array_skeleton` is the ROS side.
#pragma once

#include <rossini_core/geometry.h>

#include <string>
#include <vector>

namespace rossini_perception {

class SkeletonAdapter {
 public:
  /// `names`: the human-model joint of each entry of a sample; `model_joints`: the joints of the human model
  /// (rossini_description/human/human.yaml). `max_gap` [s]: two samples farther apart give no velocities (> 0).
  /// Throws std::invalid_argument for an empty list, a repeated name, a name the model does not have, or a bad gap.
  SkeletonAdapter(std::vector<std::string> names, const std::vector<std::string>& model_joints, double max_gap = 0.1);

  struct Sample {
    bool ok = false;
    std::string error;  ///< why the sample is refused (then nothing is to be published)
    std::vector<std::string> names;
    std::vector<rossini_core::Vec3> positions;   ///< [m] in the tracker's frame
    std::vector<rossini_core::Vec3> velocities;  ///< [m/s]; empty for the first sample and after a gap
  };
  /// One sample at `stamp` [s]. Refused, naming the fault: a count other than names().size(), a non-finite
  /// position (the joint named), a stamp that does not advance past the last accepted sample's. A refused sample
  /// leaves the adapter's state as it was.
  Sample convert(double stamp, const std::vector<rossini_core::Vec3>& positions);
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  double max_gap_;
  bool have_last_ = false;
  double last_stamp_ = 0.0;
  std::vector<rossini_core::Vec3> last_;
};

}  // namespace rossini_perception
