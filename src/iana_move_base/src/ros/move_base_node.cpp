// move_base: IANA's navigation node (move_base-compatible interface).
#include <ros/ros.h>

#include "move_base_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "move_base");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  iana_move_base::MoveBaseRos node(nh, pnh);
  ros::spin();
  return 0;
}
