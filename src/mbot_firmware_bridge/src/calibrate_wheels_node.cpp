// calibrate_wheels: finds motor/encoder polarity and fits PWM vs wheel speed per wheel and
// direction over repeated sweeps, then writes a calibration YAML.
#include <ros/ros.h>

#include "calibrate_wheels_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "calibrate_wheels");
  mbot_firmware_bridge::CalibrateWheelsRos tool(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!tool.ok()) return 1;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const bool ok = tool.run();
  spinner.stop();
  return ok ? 0 : 1;
}
