// The .msg text of every type leggo writes, as ROS 2 defines them (the
// fields, their order and types are ROS 2's; the CDR in ros_messages.cpp
// follows the same order), and leggo_msgs/FootContacts, leggo's own.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "leggo/ros/ros_messages.hpp"

namespace leggo::ros {
namespace {

struct Definition {
  const char* text;
  std::vector<const char*> uses;  // the types its fields name, in the order they first appear
};

const std::map<std::string, Definition>& definitions() {
  static const std::map<std::string, Definition> d = {
      {"builtin_interfaces/Time", {"int32 sec\nuint32 nanosec\n", {}}},
      {"std_msgs/Header", {"builtin_interfaces/Time stamp\nstring frame_id\n", {"builtin_interfaces/Time"}}},
      {"geometry_msgs/Vector3", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Point", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Quaternion", {"float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n", {}}},
      {"geometry_msgs/Pose",
       {"geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n",
        {"geometry_msgs/Point", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/PoseWithCovariance", {"geometry_msgs/Pose pose\nfloat64[36] covariance\n", {"geometry_msgs/Pose"}}},
      {"geometry_msgs/Twist",
       {"geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n", {"geometry_msgs/Vector3"}}},
      {"geometry_msgs/TwistWithCovariance",
       {"geometry_msgs/Twist twist\nfloat64[36] covariance\n", {"geometry_msgs/Twist"}}},
      {"geometry_msgs/Transform",
       {"geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
        {"geometry_msgs/Vector3", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/TransformStamped",
       {"std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
        {"std_msgs/Header", "geometry_msgs/Transform"}}},
      {"tf2_msgs/TFMessage", {"geometry_msgs/TransformStamped[] transforms\n", {"geometry_msgs/TransformStamped"}}},
      {"sensor_msgs/JointState",
       {"std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n",
        {"std_msgs/Header"}}},
      {"sensor_msgs/Imu",
       {"std_msgs/Header header\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance\n"
        "geometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n"
        "geometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n",
        {"std_msgs/Header", "geometry_msgs/Quaternion", "geometry_msgs/Vector3"}}},
      {"nav_msgs/Odometry",
       {"std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
        "geometry_msgs/TwistWithCovariance twist\n",
        {"std_msgs/Header", "geometry_msgs/PoseWithCovariance", "geometry_msgs/TwistWithCovariance"}}},
      {"diagnostic_msgs/KeyValue", {"string key\nstring value\n", {}}},
      {"diagnostic_msgs/DiagnosticStatus",
       {"byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\nbyte level\nstring name\nstring message\n"
        "string hardware_id\ndiagnostic_msgs/KeyValue[] values\n",
        {"diagnostic_msgs/KeyValue"}}},
      {"diagnostic_msgs/DiagnosticArray",
       {"std_msgs/Header header\ndiagnostic_msgs/DiagnosticStatus[] status\n",
        {"std_msgs/Header", "diagnostic_msgs/DiagnosticStatus"}}},
      {"leggo_msgs/FootContacts",
       {"# Per foot: the contact detector's verdict and normal force (from the SEA torques), and the\n"
        "# simulator's own where there is one (empty arrays on a robot).\n"
        "std_msgs/Header header\nstring[] name\nbool[] contact\nfloat64[] normal_force\nbool[] contact_truth\n"
        "float64[] normal_force_truth\n",
        {"std_msgs/Header"}}},
  };
  return d;
}

// "geometry_msgs/msg/Twist" -> "geometry_msgs/Twist".
std::string shortName(const std::string& type) {
  const auto slash = type.find("/msg/");
  return slash == std::string::npos ? type : type.substr(0, slash) + "/" + type.substr(slash + 5);
}

void dependencies(const std::string& name, std::vector<std::string>& order, std::set<std::string>& seen) {
  for (const char* used : definitions().at(name).uses) {
    if (!seen.insert(used).second) continue;
    order.push_back(used);
    dependencies(used, order, seen);
  }
}

}  // namespace

std::string messageDefinition(const std::string& type) {
  const std::string name = shortName(type);
  const auto it = definitions().find(name);
  if (it == definitions().end()) return "";
  std::string text = it->second.text;
  std::vector<std::string> order;
  std::set<std::string> seen{name};
  dependencies(name, order, seen);
  for (const std::string& used : order)
    text += std::string(80, '=') + "\nMSG: " + used + "\n" + definitions().at(used).text;
  return text;
}

}  // namespace leggo::ros
