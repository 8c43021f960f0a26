#include "mbot_panel.h"

#include <QVBoxLayout>
#include <pluginlib/class_list_macros.hpp>

#include "mbot_panel_widget.h"

namespace mbot_rviz {

// rviz's node handle namespace: ROS_NAMESPACE or a launch file's <group ns> puts rviz, and
// with it every topic, service and the action of the panel, into a robot's namespace.
MBotPanel::MBotPanel(QWidget* parent) : rviz::Panel(parent) {
  widget_ = new MBotPanelWidget(ros::NodeHandle(), this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(widget_);
}

MBotPanel::~MBotPanel() = default;

}  // namespace mbot_rviz

PLUGINLIB_EXPORT_CLASS(mbot_rviz::MBotPanel, rviz::Panel)
