// MBotPanelWidget: the MBot panel's contents (status labels and buttons) as a plain QWidget, so
// that it runs inside rviz (owned by MBotPanel) and in a test without rviz.
//
// Threads: ROS callbacks run on a private callback queue spun by one AsyncSpinner; service and
// action calls run on CallWorker threads (stop_robot on its own, so it never waits behind another
// call). Both hand their results to the GUI thread with queued invocations; only the GUI thread
// touches widgets and the status fields below.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <QString>
#include <QWidget>

#include <actionlib/client/simple_action_client.h>
#include <actionlib_msgs/GoalStatusArray.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <mbot_msgs/ExplorationStatus.h>
#include <mbot_msgs/ForkliftAction.h>
#include <mbot_msgs/ForkliftActionFeedback.h>
#include <mbot_msgs/ForkliftState.h>
#include <mbot_msgs/LocalizationStatus.h>
#include <ros/callback_queue.h>
#include <ros/message_event.h>
#include <ros/ros.h>
#include <ros/spinner.h>
#include <sensor_msgs/BatteryState.h>
#include <std_msgs/String.h>

#include "mbot_rviz/call_worker.h"
#include "mbot_rviz/status_text.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTimer;

namespace mbot_rviz {

/// What a service or action call gave: success, and the text to show (the node's message, or why
/// the call failed).
struct CallResult {
  bool ok = false;
  std::string text;
};

class MBotPanelWidget : public QWidget {
  Q_OBJECT

 public:
  /// Topics, services and the action are resolved in `nh`'s namespace (only /diagnostics is
  /// absolute).
  explicit MBotPanelWidget(const ros::NodeHandle& nh, QWidget* parent = nullptr);
  ~MBotPanelWidget() override;

  // The buttons' actions without their dialogs (each returns at once; the result shows up in the
  // "last call" / "last error" labels). Also used by the tests.
  void startExploration();
  void stopExploration();
  void saveMapTo(const QString& path);
  void globalLocalization();
  /// mode "full" or "localization_only"; map_file empty = the map built so far; initial_pose
  /// "" or "x y theta".
  void setSlamMode(const QString& mode, const QString& map_file, const QString& initial_pose);
  void cancelGoal();
  void stopRobot();
  void forkliftPick(int tag_id);
  void forkliftPlace(double x, double y, double yaw);
  void forkliftSetHeight(double height);

 private Q_SLOTS:
  void onSaveMapClicked();
  void onLocalizeClicked();
  void refresh();

 private:
  void buildWidgets();
  void subscribe();

  // ROS callbacks (spinner thread): copy and hand over to the GUI thread.
  void onLocalizationStatus(const ros::MessageEvent<const mbot_msgs::LocalizationStatus>& event);
  void onSlamMode(const std_msgs::String::ConstPtr& msg);
  void onExplorationStatus(const mbot_msgs::ExplorationStatus::ConstPtr& msg);
  void onBatteryState(const sensor_msgs::BatteryState::ConstPtr& msg);
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg);
  void onForkliftState(const mbot_msgs::ForkliftState::ConstPtr& msg);
  void onForkliftStatus(const actionlib_msgs::GoalStatusArray::ConstPtr& msg);
  void onForkliftFeedback(const mbot_msgs::ForkliftActionFeedback::ConstPtr& msg);
  void onForkliftDone(const std::string& what, const actionlib::SimpleClientGoalState& state,
                      const mbot_msgs::ForkliftResultConstPtr& result);

  // GUI thread.
  void runCall(CallWorker* worker, const QString& what, std::function<CallResult()> job);
  void showCallResult(const QString& what, const CallResult& result);
  void setLastError(const QString& source, const QString& text);
  void sendForkliftGoal(const mbot_msgs::ForkliftGoal& goal, const std::string& what);

  // Worker threads.
  CallResult callTrigger(const std::string& service, const std::string& node);
  CallResult callSaveMap(const std::string& path);

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  ros::Subscriber localization_sub_, slam_mode_sub_, exploration_sub_, battery_sub_, diagnostics_sub_;
  ros::Subscriber forklift_state_sub_, forklift_status_sub_, forklift_feedback_sub_;
  std::unique_ptr<actionlib::SimpleActionClient<mbot_msgs::ForkliftAction>> forklift_;

  // Status (GUI thread only); the times are ros::WallTime seconds of arrival.
  LocalizationInput localization_;
  double localization_time_ = 0.0;
  ExplorationInput exploration_;
  double exploration_time_ = 0.0;
  BatteryInput battery_;
  double battery_time_ = 0.0;
  LinkInput link_;
  double link_time_ = 0.0;
  ForkliftInput forklift_state_;
  double forklift_time_ = 0.0;
  double forklift_status_time_ = 0.0;
  bool forklift_goal_sent_ = false;  // worker thread only: this panel has sent a forklift goal

  QLabel* localization_label_ = nullptr;
  QLabel* exploration_label_ = nullptr;
  QLabel* battery_label_ = nullptr;
  QLabel* link_label_ = nullptr;
  QLabel* forklift_label_ = nullptr;
  QLabel* last_error_label_ = nullptr;
  QLabel* last_call_label_ = nullptr;
  QLineEdit* initial_pose_edit_ = nullptr;
  QSpinBox* tag_spin_ = nullptr;
  QDoubleSpinBox* place_x_spin_ = nullptr;
  QDoubleSpinBox* place_y_spin_ = nullptr;
  QDoubleSpinBox* place_yaw_spin_ = nullptr;
  QDoubleSpinBox* height_spin_ = nullptr;
  QTimer* refresh_timer_ = nullptr;

  // Last: destroyed first, so no job outlives the members it uses.
  std::unique_ptr<CallWorker> worker_;
  std::unique_ptr<CallWorker> stop_worker_;
};

}  // namespace mbot_rviz
