// The MBot panel widget without rviz (Qt offscreen) against this node's publishers, fake services
// and a fake forklift action server, plus fake_slam_node.py (slam_node: save_map, set_slam_mode).
// The test node runs as "mcl_node" (panel_widgets.test), so its localization_status comes from a
// node of that name, as mcl_node's would.
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>

#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QTimer>

#include <actionlib/server/simple_action_server.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <mbot_msgs/ExplorationStatus.h>
#include <mbot_msgs/ForkliftAction.h>
#include <mbot_msgs/ForkliftState.h>
#include <mbot_msgs/LocalizationStatus.h>
#include <ros/ros.h>
#include <sensor_msgs/BatteryState.h>
#include <std_srvs/Empty.h>
#include <std_srvs/Trigger.h>

#include "mbot_panel_widget.h"

using mbot_rviz::MBotPanelWidget;
using Clock = std::chrono::steady_clock;

namespace {

MBotPanelWidget* panel = nullptr;
ros::NodeHandle* nh = nullptr;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

QString text(const char* name) {
  auto* l = panel->findChild<QLabel*>(name);
  return l ? l->text() : QString("<no label %1>").arg(name);
}

QPushButton* buttonNamed(const char* name) {
  auto* b = panel->findChild<QPushButton*>(name);
  EXPECT_NE(b, nullptr) << name;
  return b;
}

/// Runs the GUI event loop until pred() or the timeout; `tick`, if given, runs every 100 ms.
bool waitFor(const std::function<bool()>& pred, double timeout_s, const std::function<void()>& tick = {}) {
  const auto start = Clock::now();
  auto last_tick = start - std::chrono::seconds(1);
  while (seconds(start, Clock::now()) < timeout_s) {
    if (tick && seconds(last_tick, Clock::now()) >= 0.1) {
      tick();
      last_tick = Clock::now();
    }
    QApplication::processEvents();
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

bool labelHas(const char* name, const QString& part) { return text(name).contains(part); }

template <class Msg>
bool publishUntil(ros::Publisher& pub, const Msg& msg, const char* label, const QString& part) {
  return waitFor([&] { return labelHas(label, part); }, 10.0, [&] { pub.publish(msg); });
}

#define EXPECT_LABEL(label, part) \
  EXPECT_TRUE(waitFor([&] { return labelHas(label, part); }, 10.0)) << label << " says: " << text(label).toStdString()

// ---- fakes ----------------------------------------------------------------------------------------

std::atomic<int> global_localization_calls{0};
std::mutex goals_mutex;
std::vector<mbot_msgs::ForkliftGoal> goals;
std::atomic<bool> forklift_preempted{false};

mbot_msgs::ForkliftGoal lastGoal() {
  std::lock_guard<std::mutex> lock(goals_mutex);
  return goals.empty() ? mbot_msgs::ForkliftGoal() : goals.back();
}
size_t goalCount() {
  std::lock_guard<std::mutex> lock(goals_mutex);
  return goals.size();
}

using Server = actionlib::SimpleActionServer<mbot_msgs::ForkliftAction>;
Server* forklift_server = nullptr;

void executeForklift(const mbot_msgs::ForkliftGoalConstPtr& goal) {
  {
    std::lock_guard<std::mutex> lock(goals_mutex);
    goals.push_back(*goal);
  }
  mbot_msgs::ForkliftResult result;
  if (goal->command == mbot_msgs::ForkliftGoal::PICK && goal->tag_id == 3) {  // runs until canceled
    mbot_msgs::ForkliftFeedback fb;
    fb.phase = mbot_msgs::ForkliftFeedback::LIFTING;
    for (int i = 0; i < 300 && ros::ok(); ++i) {
      if (forklift_server->isPreemptRequested()) {
        forklift_preempted = true;
        result.reason = "canceled by the client";
        forklift_server->setPreempted(result);
        return;
      }
      forklift_server->publishFeedback(fb);
      ros::WallDuration(0.05).sleep();
    }
    result.reason = "never canceled";
    forklift_server->setAborted(result);
  } else if (goal->command == mbot_msgs::ForkliftGoal::PICK) {
    result.reason = "tag " + std::to_string(goal->tag_id) + " not seen";
    forklift_server->setAborted(result, result.reason);
  } else {
    result.success = true;
    forklift_server->setSucceeded(result);
  }
}

template <class Srv>
ros::ServiceServer serve(ros::NodeHandle& n, const std::string& name,
                         boost::function<bool(typename Srv::Request&, typename Srv::Response&)> callback) {
  return n.advertiseService(name, callback);
}

}  // namespace

// ---- status labels --------------------------------------------------------------------------------

TEST(Panel, StartsWithNothingKnown) {
  EXPECT_EQ(text("localization_label"), "no localization");
  EXPECT_EQ(text("exploration_label"), "no exploration status");
  EXPECT_EQ(text("battery_label"), "no battery status");
  EXPECT_EQ(text("link_label"), "no serial link status");
  EXPECT_EQ(text("forklift_label"), "no forklift status");
  EXPECT_EQ(text("last_error_label"), "none");
}

TEST(Panel, StatusLabelsShowTheValues) {
  ASSERT_EQ(ros::this_node::getName(), "/mcl_node") << "panel_widgets.test names this node mcl_node";
  ros::Publisher loc = nh->advertise<mbot_msgs::LocalizationStatus>("localization_status", 1, true);
  mbot_msgs::LocalizationStatus l;
  l.state = mbot_msgs::LocalizationStatus::LOCALIZED;
  l.state_name = "localized";
  l.fit = 0.83f;
  l.particles = 500;
  EXPECT_TRUE(publishUntil(loc, l, "localization_label", "MCL: localized (fit 0.83, 500 particles)"))
      << text("localization_label").toStdString();

  ros::Publisher expl = nh->advertise<mbot_msgs::ExplorationStatus>("exploration_status", 1);
  mbot_msgs::ExplorationStatus e;
  e.state = mbot_msgs::ExplorationStatus::IN_PROGRESS;
  e.frontier_count = 5;
  e.explored_area = 12.5f;
  EXPECT_TRUE(publishUntil(expl, e, "exploration_label", "exploring: 5 frontiers, 12.5 m^2 known"))
      << text("exploration_label").toStdString();

  ros::Publisher bat = nh->advertise<sensor_msgs::BatteryState>("battery_state", 1);
  sensor_msgs::BatteryState b;
  b.voltage = 7.42f;
  b.percentage = std::nanf("");
  EXPECT_TRUE(publishUntil(bat, b, "battery_label", "7.42 V")) << text("battery_label").toStdString();

  ros::Publisher diag = nh->advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 1);
  diagnostic_msgs::DiagnosticArray d;
  diagnostic_msgs::DiagnosticStatus other;  // another node's status is not the link
  other.name = "mcl_node: localization";
  other.level = diagnostic_msgs::DiagnosticStatus::ERROR;
  other.message = "no map";
  diagnostic_msgs::DiagnosticStatus s;
  s.name = "mbot_bridge_node: serial link";
  s.level = diagnostic_msgs::DiagnosticStatus::OK;
  s.message = "link up";
  for (const auto& kv : {std::make_pair("connected", "true"), std::make_pair("frames per second", "200.0"),
                         std::make_pair("rejected frames per second", "1.5")}) {
    diagnostic_msgs::KeyValue v;
    v.key = kv.first;
    v.value = kv.second;
    s.values.push_back(v);
  }
  d.status = {other, s};
  EXPECT_TRUE(publishUntil(diag, d, "link_label", "OK: 200.0 frames/s, 1.5 rejected/s")) << text("link_label").toStdString();
  EXPECT_EQ(text("last_error_label"), "none") << "another node's ERROR is not the link's";

  ros::Publisher fork = nh->advertise<mbot_msgs::ForkliftState>("forklift_state", 1);
  mbot_msgs::ForkliftState f;
  f.state = mbot_msgs::ForkliftState::HOLDING;
  f.height = 0.052f;
  f.target_height = 0.05f;
  f.carrying = true;
  EXPECT_TRUE(publishUntil(fork, f, "forklift_label", "holding at 0.052 m, carrying")) << text("forklift_label").toStdString();
}

TEST(Panel, ErrorsFromTheNodesShowAsLastError) {
  ros::Publisher diag = nh->advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 1);
  diagnostic_msgs::DiagnosticArray d;
  diagnostic_msgs::DiagnosticStatus s;
  s.name = "mbot_bridge_node: serial link";
  s.level = diagnostic_msgs::DiagnosticStatus::ERROR;
  s.message = "serial port closed";
  d.status = {s};
  EXPECT_TRUE(publishUntil(diag, d, "last_error_label", "serial port closed")) << text("last_error_label").toStdString();
  EXPECT_LABEL("link_label", "ERROR");
  EXPECT_LABEL("last_error_label", "mbot_bridge_node: serial link: ERROR: serial port closed");

  ros::Publisher expl = nh->advertise<mbot_msgs::ExplorationStatus>("exploration_status", 1);
  mbot_msgs::ExplorationStatus e;
  e.state = mbot_msgs::ExplorationStatus::FAILED;
  e.reason = "no path home";
  EXPECT_TRUE(publishUntil(expl, e, "last_error_label", "exploration: no path home")) << text("last_error_label").toStdString();
  EXPECT_LABEL("exploration_label", "FAILED");

  ros::Publisher fork = nh->advertise<mbot_msgs::ForkliftState>("forklift_state", 1);
  mbot_msgs::ForkliftState f;
  f.state = mbot_msgs::ForkliftState::FAULT;
  f.reason = "stall: the lift did not move";
  EXPECT_TRUE(publishUntil(fork, f, "last_error_label", "forklift: FAULT: stall: the lift did not move"))
      << text("last_error_label").toStdString();

  ros::Publisher loc = nh->advertise<mbot_msgs::LocalizationStatus>("localization_status", 1, true);
  mbot_msgs::LocalizationStatus l;
  l.state = mbot_msgs::LocalizationStatus::LOST;
  l.state_name = "lost";
  l.fit = 0.12f;
  EXPECT_TRUE(publishUntil(loc, l, "last_error_label", "mcl_node: localization lost (fit 0.12)"))
      << text("last_error_label").toStdString();
  EXPECT_LABEL("localization_label", "MCL: lost");
  // the error carries its time
  EXPECT_TRUE(QRegExp("^\\[\\d\\d:\\d\\d:\\d\\d\\] .*").exactMatch(text("last_error_label"))) << text("last_error_label").toStdString();
}

// ---- calls ----------------------------------------------------------------------------------------

TEST(Panel, AFailedCallShowsItsReason) {
  buttonNamed("start_exploration_button")->click();
  EXPECT_LABEL("last_error_label", "explore/start: no map yet");
  EXPECT_LABEL("last_call_label", "explore/start: no map yet");
}

TEST(Panel, AMissingServiceIsAFailedCallWithItsReason) {
  const auto start = Clock::now();
  buttonNamed("stop_exploration_button")->click();
  EXPECT_LABEL("last_error_label", "explore/stop is not advertised: is explore_node running?");
  EXPECT_LT(seconds(start, Clock::now()), 5.0) << "a missing service must not be waited for long";
}

TEST(Panel, ASlowCallDoesNotBlockTheGuiThread) {
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
  timer.start(20);
  const auto start = Clock::now();
  buttonNamed("stop_robot_button")->click();  // the fake stop_robot answers after 2 s
  const double click_s = seconds(start, Clock::now());
  EXPECT_LABEL("last_call_label", "stop_robot: calling...");
  double longest_gap = 0.0;
  auto last = Clock::now();
  const bool done = waitFor([&] {
    const auto t = Clock::now();
    longest_gap = std::max(longest_gap, seconds(last, t));
    last = t;
    return labelHas("last_call_label", "stop_robot: robot stopped");
  }, 10.0);
  const double call_s = seconds(start, Clock::now());
  EXPECT_TRUE(done) << text("last_call_label").toStdString();
  // Bounds far from both cases (loaded CI machines): blocked, the click takes 2 s and the timer
  // stops; running, the click takes microseconds and the loop turns every ~10 ms.
  EXPECT_GE(call_s, 1.8) << "the fake stop_robot takes 2 s: the test would not show a block";
  EXPECT_LT(click_s, 1.0) << "the click waited for the call";
  EXPECT_LT(longest_gap, 1.0) << "the event loop stalled while the call ran";
  EXPECT_GE(ticks, static_cast<int>(0.25 * call_s / 0.02)) << "a 20 ms QTimer fired " << ticks << " times in " << call_s << " s";
}

TEST(Panel, GlobalLocalizationCallsTheService) {
  const int before = global_localization_calls;
  buttonNamed("global_localization_button")->click();
  EXPECT_LABEL("last_call_label", "global_localization: particles spread");
  EXPECT_EQ(global_localization_calls, before + 1);
}

TEST(Panel, SaveMapSetsTheProvidersSavePathAndCallsIt) {
  ros::param::del("/slam_node/save_path");
  const std::string path = "/tmp/mbot_rviz_test_map.yaml";
  panel->saveMapTo(QString::fromStdString(path));
  // fake_slam_node answers with the ~save_path it reads when called
  EXPECT_LABEL("last_call_label", QString::fromStdString("save_map: (/slam_node) saved " + path));
  std::string set;
  EXPECT_TRUE(ros::param::get("/slam_node/save_path", set));
  EXPECT_EQ(set, path);
}

TEST(Panel, SetSlamModeSendsTheRequestAndShowsTheMode) {
  panel->setSlamMode("localization_only", "", "1 2 0.5");
  EXPECT_LABEL("last_call_label", "set_slam_mode localization_only: switched to localization_only");
  std::string mode, map_file, pose;
  ros::param::get("/slam_node/last_mode", mode);
  ros::param::get("/slam_node/last_map_file", map_file);
  ros::param::get("/slam_node/last_initial_pose", pose);
  EXPECT_EQ(mode, "localization_only");
  EXPECT_EQ(map_file, "");
  EXPECT_EQ(pose, "1 2 0.5");
  EXPECT_LABEL("localization_label", "SLAM localization-only: localized (fit 0.91)");

  panel->setSlamMode("localization_only", "/nonexistent/map.yaml", "");
  EXPECT_LABEL("last_error_label", "set_slam_mode localization_only: cannot read /nonexistent/map.yaml");

  buttonNamed("slam_full_button")->click();
  EXPECT_LABEL("last_call_label", "set_slam_mode full: switched to full");
  EXPECT_LABEL("localization_label", "SLAM (mapping)");
}

TEST(Panel, ForkliftButtonsSendTheirGoals) {
  panel->findChild<QSpinBox*>("tag_spin")->setValue(7);
  size_t n = goalCount();
  buttonNamed("pick_button")->click();
  EXPECT_LABEL("last_error_label", "forklift PICK tag 7: failed (ABORTED): tag 7 not seen");
  ASSERT_EQ(goalCount(), n + 1);
  EXPECT_EQ(lastGoal().command, mbot_msgs::ForkliftGoal::PICK);
  EXPECT_EQ(lastGoal().tag_id, 7);

  panel->findChild<QDoubleSpinBox*>("place_x_spin")->setValue(1.0);
  panel->findChild<QDoubleSpinBox*>("place_y_spin")->setValue(-2.0);
  panel->findChild<QDoubleSpinBox*>("place_yaw_spin")->setValue(0.5);
  buttonNamed("place_button")->click();
  EXPECT_LABEL("last_call_label", "forklift PLACE (1.00, -2.00, 0.50): done");
  ASSERT_EQ(goalCount(), n + 2);
  mbot_msgs::ForkliftGoal g = lastGoal();
  EXPECT_EQ(g.command, mbot_msgs::ForkliftGoal::PLACE);
  EXPECT_EQ(g.place_pose.header.frame_id, "map");
  EXPECT_NEAR(g.place_pose.pose.position.x, 1.0, 1e-9);
  EXPECT_NEAR(g.place_pose.pose.position.y, -2.0, 1e-9);
  EXPECT_NEAR(2.0 * std::atan2(g.place_pose.pose.orientation.z, g.place_pose.pose.orientation.w), 0.5, 1e-9);

  panel->findChild<QDoubleSpinBox*>("height_spin")->setValue(0.04);
  buttonNamed("set_height_button")->click();
  EXPECT_LABEL("last_call_label", "forklift SET_HEIGHT 0.040 m: done");
  ASSERT_EQ(goalCount(), n + 3);
  EXPECT_EQ(lastGoal().command, mbot_msgs::ForkliftGoal::SET_HEIGHT);
  EXPECT_NEAR(lastGoal().height, 0.04, 1e-6);
}

TEST(Panel, CancelGoalCallsCancelGoalAndCancelsTheForkliftGoal) {
  forklift_preempted = false;
  panel->forkliftPick(3);  // the fake runs it in phase LIFTING until canceled
  EXPECT_LABEL("forklift_label", "goal: lifting");
  buttonNamed("cancel_goal_button")->click();
  EXPECT_TRUE(waitFor([] { return forklift_preempted.load(); }, 10.0)) << "the forklift goal was not canceled";
  EXPECT_LABEL("last_call_label", "forklift PICK tag 3: canceled");
  EXPECT_FALSE(labelHas("last_error_label", "cancel_goal")) << text("last_error_label").toStdString();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "mcl_node");
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  ros::NodeHandle node;
  nh = &node;
  ros::AsyncSpinner spinner(2);
  spinner.start();

  ros::ServiceServer start = serve<std_srvs::Trigger>(node, 
      "explore/start", [](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
        res.success = false;
        res.message = "no map yet";
        return true;
      });
  ros::ServiceServer stop = serve<std_srvs::Trigger>(node, 
      "stop_robot", [](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
        ros::WallDuration(2.0).sleep();
        res.success = true;
        res.message = "robot stopped";
        return true;
      });
  ros::ServiceServer cancel = serve<std_srvs::Trigger>(node, 
      "cancel_goal", [](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
        res.success = true;
        res.message = "goal canceled";
        return true;
      });
  ros::ServiceServer global = serve<std_srvs::Empty>(node, 
      "global_localization", [](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
        ++global_localization_calls;
        return true;
      });
  Server server(node, "forklift", &executeForklift, false);
  forklift_server = &server;
  server.start();

  // fake_slam_node must be up before the tests (it runs from the same launch file)
  for (int i = 0; i < 100 && !ros::service::exists("set_slam_mode", false); ++i) ros::WallDuration(0.1).sleep();

  int result = 0;
  {
    MBotPanelWidget widget(node);
    widget.resize(400, 700);
    widget.show();
    panel = &widget;
    result = RUN_ALL_TESTS();
    panel = nullptr;
  }
  server.shutdown();
  spinner.stop();
  return result;
}
