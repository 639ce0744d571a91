/// @file scene_map.h
/// Semantic scene map of section 4.2.2 (ROS-free): the cell's objects with their pose and status. An
/// object observed away from its cell pose (beyond a tolerance), missing from the observations, or
/// flagged damaged changes status; every status change is an event the cognitive layer can use to run
/// the assignment again.
#pragma once

#include <rossini_core/description.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rossini_perception {

enum class ObjectStatus : std::uint8_t { Ok = 0, Moved = 1, Missing = 2, Damaged = 3 };  ///< = SceneObject STATUS_*
std::string statusName(ObjectStatus s);

struct SceneObjectState {
  std::string id, type, area;
  rossini_core::Vec3 size = rossini_core::Vec3::Zero();        ///< [m]
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();  ///< [m] pose in the cell file, `world`
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();      ///< [m] last observed pose (= expected until observed)
  ObjectStatus status = ObjectStatus::Ok;
};

/// One observation of an object (e.g. a SceneObject of the simulator's kSimObjects).
struct ObjectObservation {
  std::string id;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool damaged = false;
};

struct SceneEvent {
  std::string id;
  ObjectStatus from, to;
  std::string description;  ///< human-readable, e.g. "shape_circle: ok -> moved (0.054 m from its cell pose)"
};

class SceneMap {
 public:
  struct Params {
    double position_tolerance = 0.02;  ///< [m] displacement beyond which an object is "moved"
    double angle_tolerance = 0.1;      ///< [rad] rotation beyond which an object is "moved"
  };
  SceneMap(const rossini_core::CellDescription& cell, Params params);

  /// Applies one complete observation set (every object the sensor sees). Objects of the cell absent
  /// from it become Missing; damaged > missing > moved > ok. Unknown ids are ignored (returned in
  /// `unknown`). Returns the status changes.
  std::vector<SceneEvent> observe(const std::vector<ObjectObservation>& observations,
                                  std::vector<std::string>* unknown = nullptr);
  const std::vector<SceneObjectState>& objects() const { return objects_; }

 private:
  Params params_;
  std::vector<SceneObjectState> objects_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace rossini_perception
