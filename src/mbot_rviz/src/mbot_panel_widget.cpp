#include "mbot_panel_widget.h"

#include <cmath>
#include <utility>

#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMetaObject>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <mbot_msgs/SetSlamMode.h>
#include <ros/master.h>
#include <std_srvs/Empty.h>
#include <std_srvs/Trigger.h>

namespace mbot_rviz {

// The status structs carry the message constants as plain ints (status_text.h).
static_assert(mbot_msgs::LocalizationStatus::LOCALIZED == 2 && mbot_msgs::LocalizationStatus::LOST == 3, "");
static_assert(mbot_msgs::ExplorationStatus::IN_PROGRESS == 0 && mbot_msgs::ExplorationStatus::RETURNING_HOME == 1 &&
                  mbot_msgs::ExplorationStatus::COMPLETE == 2 && mbot_msgs::ExplorationStatus::FAILED == 3 &&
                  mbot_msgs::ExplorationStatus::IDLE == 4, "");
static_assert(mbot_msgs::ForkliftState::IDLE == 0 && mbot_msgs::ForkliftState::MOVING == 1 &&
                  mbot_msgs::ForkliftState::HOLDING == 2 && mbot_msgs::ForkliftState::FAULT == 3, "");
static_assert(mbot_msgs::ForkliftFeedback::SEARCHING == 0 && mbot_msgs::ForkliftFeedback::INSERTING == 7, "");
static_assert(mbot_msgs::ForkliftGoal::PICK == 0 && mbot_msgs::ForkliftGoal::PLACE == 1 &&
                  mbot_msgs::ForkliftGoal::SET_HEIGHT == 2, "");

namespace {

constexpr double kServiceWaitS = 0.5;  // how long a call waits for its service to be advertised
constexpr double kActionWaitS = 1.0;   // ... for the forklift action server

double now() { return ros::WallTime::now().toSec(); }

QString qs(const std::string& s) { return QString::fromStdString(s); }

QString clock() { return QDateTime::currentDateTime().toString("HH:mm:ss"); }

QLabel* statusLabel(const char* name) {
  auto* l = new QLabel("-");
  l->setObjectName(name);
  l->setWordWrap(true);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return l;
}

QPushButton* button(const char* text, const char* name, const char* tip) {
  auto* b = new QPushButton(text);
  b->setObjectName(name);
  b->setToolTip(tip);
  return b;
}

/// A scroll area that asks for its whole content's height (QScrollArea asks for at most 24 lines),
/// so that rviz gives the panel its room when the dock has it, and scrolls only when it has not.
class FullHintScrollArea : public QScrollArea {
 public:
  QSize sizeHint() const override {
    QSize s = QScrollArea::sizeHint();
    if (widget()) s.setHeight(widget()->sizeHint().height() + 2 * frameWidth());
    return s;
  }
};

}  // namespace

MBotPanelWidget::MBotPanelWidget(const ros::NodeHandle& nh, QWidget* parent) : QWidget(parent), nh_(nh) {
  nh_.setCallbackQueue(&queue_);
  worker_ = std::make_unique<CallWorker>();
  stop_worker_ = std::make_unique<CallWorker>();
  buildWidgets();
  subscribe();
  forklift_ = std::make_unique<actionlib::SimpleActionClient<mbot_msgs::ForkliftAction>>(nh_, "forklift", false);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
  refresh_timer_ = new QTimer(this);
  connect(refresh_timer_, &QTimer::timeout, this, &MBotPanelWidget::refresh);
  refresh_timer_->start(500);
  refresh();
}

MBotPanelWidget::~MBotPanelWidget() {
  // Calls first (a running one may still use the action client), then the callbacks.
  stop_worker_->stop();
  worker_->stop();
  spinner_->stop();
  forklift_.reset();
  for (ros::Subscriber* s : {&localization_sub_, &slam_mode_sub_, &exploration_sub_, &battery_sub_, &diagnostics_sub_,
                             &forklift_state_sub_, &forklift_status_sub_, &forklift_feedback_sub_}) {
    s->shutdown();
  }
}

void MBotPanelWidget::buildWidgets() {
  auto* status_box = new QGroupBox("Status");
  auto* form = new QFormLayout(status_box);
  form->setContentsMargins(6, 4, 6, 4);
  form->setVerticalSpacing(3);
  localization_label_ = statusLabel("localization_label");
  exploration_label_ = statusLabel("exploration_label");
  battery_label_ = statusLabel("battery_label");
  link_label_ = statusLabel("link_label");
  forklift_label_ = statusLabel("forklift_label");
  last_error_label_ = statusLabel("last_error_label");
  last_error_label_->setText("none");
  last_error_label_->setStyleSheet("color: #c00000;");
  last_call_label_ = statusLabel("last_call_label");
  last_call_label_->setText("none");
  form->addRow("Localization:", localization_label_);
  form->addRow("Exploration:", exploration_label_);
  form->addRow("Battery:", battery_label_);
  form->addRow("Link:", link_label_);
  form->addRow("Forklift:", forklift_label_);
  form->addRow("Last error:", last_error_label_);
  form->addRow("Last call:", last_call_label_);

  auto* robot_box = new QGroupBox("Exploration, map, localization");
  auto* grid = new QGridLayout(robot_box);
  auto* start = button("Start exploration", "start_exploration_button", "explore/start (std_srvs/Trigger, explore_node)");
  auto* stop = button("Stop exploration", "stop_exploration_button", "explore/stop (std_srvs/Trigger, explore_node)");
  auto* save = button("Save map...", "save_map_button",
                      "sets <provider>/save_path, then calls save_map (std_srvs/Trigger, slam_node or mapping_node)");
  auto* global = button("Global localization", "global_localization_button",
                        "global_localization (std_srvs/Empty, mcl_node)");
  auto* slam = button("SLAM (full)", "slam_full_button", "set_slam_mode mode=full (mbot_msgs/SetSlamMode, slam_node)");
  auto* localize = button("Localize on map...", "slam_localize_button",
                          "set_slam_mode mode=localization_only (mbot_msgs/SetSlamMode, slam_node)");
  initial_pose_edit_ = new QLineEdit;
  initial_pose_edit_->setObjectName("initial_pose_edit");
  initial_pose_edit_->setPlaceholderText("initial pose \"x y theta\" (empty: keep)");
  auto* cancel = button("Cancel goal", "cancel_goal_button",
                        "cancel_goal (std_srvs/Trigger, planner_node); also cancels a running forklift goal");
  grid->addWidget(start, 0, 0);
  grid->addWidget(stop, 0, 1);
  grid->addWidget(save, 1, 0);
  grid->addWidget(global, 1, 1);
  grid->addWidget(slam, 2, 0);
  grid->addWidget(localize, 2, 1);
  grid->addWidget(initial_pose_edit_, 3, 0, 1, 2);

  auto* stop_robot = button("STOP ROBOT", "stop_robot_button",
                            "stop_robot (std_srvs/Trigger, robot_control): zero cmd_vel, cancel every goal and action");
  stop_robot->setMinimumHeight(44);
  stop_robot->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  cancel->setMinimumHeight(44);
  cancel->setStyleSheet("QPushButton { font-weight: bold; }");
  stop_robot->setStyleSheet(
      "QPushButton { background-color: #d00000; color: white; font-weight: bold; font-size: 16pt; }"
      "QPushButton:pressed { background-color: #900000; }");

  auto* fork_box = new QGroupBox("Forklift (action forklift)");
  auto* fgrid = new QGridLayout(fork_box);
  tag_spin_ = new QSpinBox;
  tag_spin_->setObjectName("tag_spin");
  tag_spin_->setRange(0, 586);
  tag_spin_->setPrefix("tag ");
  auto* pick = button("Pick", "pick_button", "forklift goal PICK tag_id (mbot_msgs/Forklift, forklift_node)");
  auto spin = [](const char* name, double lo, double hi, double step, int decimals, const char* suffix) {
    auto* s = new QDoubleSpinBox;
    s->setObjectName(name);
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    return s;
  };
  place_x_spin_ = spin("place_x_spin", -100.0, 100.0, 0.1, 2, " m");
  place_y_spin_ = spin("place_y_spin", -100.0, 100.0, 0.1, 2, " m");
  place_yaw_spin_ = spin("place_yaw_spin", -M_PI, M_PI, 0.1, 2, " rad");
  auto* place = button("Place", "place_button", "forklift goal PLACE at (x, y, yaw) in the map frame");
  height_spin_ = spin("height_spin", 0.0, 1.0, 0.01, 3, " m");
  auto* set_height = button("Set height", "set_height_button", "forklift goal SET_HEIGHT height [m]");
  fgrid->addWidget(tag_spin_, 0, 0, 1, 3);
  fgrid->addWidget(pick, 0, 3);
  fgrid->addWidget(place_x_spin_, 1, 0);
  fgrid->addWidget(place_y_spin_, 1, 1);
  fgrid->addWidget(place_yaw_spin_, 1, 2);
  fgrid->addWidget(place, 1, 3);
  fgrid->addWidget(height_spin_, 2, 0, 1, 3);
  fgrid->addWidget(set_height, 2, 3);

  // Status and STOP ROBOT always in view; the other buttons scroll when the dock is short, so
  // the panel never forces rviz's window taller than its saved geometry.
  auto* buttons = new QWidget;
  auto* buttons_layout = new QVBoxLayout(buttons);
  buttons_layout->setContentsMargins(0, 0, 0, 0);
  buttons_layout->addWidget(robot_box);
  buttons_layout->addWidget(fork_box);
  buttons_layout->addStretch(1);
  auto* scroll = new FullHintScrollArea;
  scroll->setObjectName("buttons_scroll_area");
  scroll->setWidget(buttons);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumHeight(60);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(status_box);
  auto* stop_row = new QHBoxLayout;
  stop_row->addWidget(stop_robot, 3);
  stop_row->addWidget(cancel, 1);
  layout->addLayout(stop_row);
  layout->addWidget(scroll, 1);

  connect(start, &QPushButton::clicked, this, [this] { startExploration(); });
  connect(stop, &QPushButton::clicked, this, [this] { stopExploration(); });
  connect(save, &QPushButton::clicked, this, &MBotPanelWidget::onSaveMapClicked);
  connect(global, &QPushButton::clicked, this, [this] { globalLocalization(); });
  connect(slam, &QPushButton::clicked, this, [this] { setSlamMode("full", "", ""); });
  connect(localize, &QPushButton::clicked, this, &MBotPanelWidget::onLocalizeClicked);
  connect(cancel, &QPushButton::clicked, this, [this] { cancelGoal(); });
  connect(stop_robot, &QPushButton::clicked, this, [this] { stopRobot(); });
  connect(pick, &QPushButton::clicked, this, [this] { forkliftPick(tag_spin_->value()); });
  connect(place, &QPushButton::clicked, this,
          [this] { forkliftPlace(place_x_spin_->value(), place_y_spin_->value(), place_yaw_spin_->value()); });
  connect(set_height, &QPushButton::clicked, this, [this] { forkliftSetHeight(height_spin_->value()); });
}

void MBotPanelWidget::subscribe() {
  localization_sub_ = nh_.subscribe("localization_status", 5, &MBotPanelWidget::onLocalizationStatus, this);
  slam_mode_sub_ = nh_.subscribe("slam_mode", 5, &MBotPanelWidget::onSlamMode, this);
  exploration_sub_ = nh_.subscribe("exploration_status", 5, &MBotPanelWidget::onExplorationStatus, this);
  battery_sub_ = nh_.subscribe("battery_state", 5, &MBotPanelWidget::onBatteryState, this);
  diagnostics_sub_ = nh_.subscribe("/diagnostics", 20, &MBotPanelWidget::onDiagnostics, this);
  forklift_state_sub_ = nh_.subscribe("forklift_state", 5, &MBotPanelWidget::onForkliftState, this);
  forklift_status_sub_ = nh_.subscribe("forklift/status", 5, &MBotPanelWidget::onForkliftStatus, this);
  forklift_feedback_sub_ = nh_.subscribe("forklift/feedback", 5, &MBotPanelWidget::onForkliftFeedback, this);
}

// ---- ROS callbacks (spinner thread) -------------------------------------------------------------

void MBotPanelWidget::onLocalizationStatus(const ros::MessageEvent<const mbot_msgs::LocalizationStatus>& event) {
  const mbot_msgs::LocalizationStatus::ConstPtr msg = event.getConstMessage();
  const std::string publisher = event.getPublisherName();
  QMetaObject::invokeMethod(this, [this, msg, publisher] {
    const bool was_lost = localization_.have_status && localization_.state == mbot_msgs::LocalizationStatus::LOST &&
                          localization_.status_age_s <= kStaleAfterS;
    localization_.have_status = true;
    localization_.publisher = publisher;
    localization_.state = msg->state;
    localization_.state_name = msg->state_name;
    localization_.fit = msg->fit;
    localization_.particles = msg->particles;
    localization_.status_age_s = 0.0;
    localization_time_ = now();
    if (msg->state == mbot_msgs::LocalizationStatus::LOST && !was_lost) {
      setLastError(qs(baseName(publisher)), QString("localization lost (fit %1)").arg(msg->fit, 0, 'f', 2));
    }
    refresh();
  }, Qt::QueuedConnection);
}

void MBotPanelWidget::onSlamMode(const std_msgs::String::ConstPtr& msg) {
  QMetaObject::invokeMethod(this, [this, msg] {
    localization_.have_slam_mode = true;
    localization_.slam_mode = msg->data;
    refresh();
  }, Qt::QueuedConnection);
}

void MBotPanelWidget::onExplorationStatus(const mbot_msgs::ExplorationStatus::ConstPtr& msg) {
  QMetaObject::invokeMethod(this, [this, msg] {
    const bool failed = msg->state == mbot_msgs::ExplorationStatus::FAILED;
    if (failed && !(exploration_.have && exploration_.state == msg->state && exploration_.reason == msg->reason)) {
      setLastError("exploration", qs(msg->reason.empty() ? "failed (no reason given)" : msg->reason));
    }
    exploration_.have = true;
    exploration_.state = msg->state;
    exploration_.frontier_count = msg->frontier_count;
    exploration_.explored_area = msg->explored_area;
    exploration_.reason = msg->reason;
    exploration_time_ = now();
    refresh();
  }, Qt::QueuedConnection);
}

void MBotPanelWidget::onBatteryState(const sensor_msgs::BatteryState::ConstPtr& msg) {
  QMetaObject::invokeMethod(this, [this, msg] {
    battery_.have = true;
    battery_.voltage = msg->voltage;
    battery_.percentage = msg->percentage;
    battery_time_ = now();
    refresh();
  }, Qt::QueuedConnection);
}

void MBotPanelWidget::onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
  for (const diagnostic_msgs::DiagnosticStatus& st : msg->status) {
    if (!isSerialLinkStatus(st.name)) continue;
    LinkInput in;
    in.have = true;
    in.level = st.level;
    in.message = st.message;
    for (const diagnostic_msgs::KeyValue& kv : st.values) {
      if (kv.key == "frames per second") in.frames_per_second = kv.value;
      if (kv.key == "rejected frames per second") in.rejected_frames_per_second = kv.value;
      if (kv.key == "connected") in.connected = kv.value;
    }
    const std::string name = st.name;
    QMetaObject::invokeMethod(this, [this, in, name] {
      const bool problem = in.level == diagnostic_msgs::DiagnosticStatus::WARN ||
                           in.level == diagnostic_msgs::DiagnosticStatus::ERROR;
      if (problem && !(link_.have && link_.level == in.level && link_.message == in.message)) {
        setLastError(qs(name), qs(diagnosticLevelWord(in.level) + ": " + in.message));
      }
      link_ = in;
      link_time_ = now();
      refresh();
    }, Qt::QueuedConnection);
    return;  // one bridge
  }
}

void MBotPanelWidget::onForkliftState(const mbot_msgs::ForkliftState::ConstPtr& msg) {
  QMetaObject::invokeMethod(this, [this, msg] {
    const bool fault = msg->state == mbot_msgs::ForkliftState::FAULT;
    if (fault && !(forklift_state_.have && forklift_state_.state == msg->state && forklift_state_.reason == msg->reason)) {
      setLastError("forklift", qs("FAULT: " + msg->reason));
    }
    forklift_state_.have = true;
    forklift_state_.state = msg->state;
    forklift_state_.height = msg->height;
    forklift_state_.target_height = msg->target_height;
    forklift_state_.carrying = msg->carrying;
    forklift_state_.reason = msg->reason;
    forklift_time_ = now();
    refresh();
  }, Qt::QueuedConnection);
}

void MBotPanelWidget::onForkliftStatus(const actionlib_msgs::GoalStatusArray::ConstPtr& msg) {
  bool active = false;
  for (const actionlib_msgs::GoalStatus& s : msg->status_list) {
    active = active || s.status == actionlib_msgs::GoalStatus::PENDING || s.status == actionlib_msgs::GoalStatus::ACTIVE ||
             s.status == actionlib_msgs::GoalStatus::PREEMPTING || s.status == actionlib_msgs::GoalStatus::RECALLING;
  }
  QMetaObject::invokeMethod(this, [this, active] {
    if (!active) forklift_state_.have_phase = false;
    forklift_state_.goal_active = active;
    forklift_status_time_ = now();
  }, Qt::QueuedConnection);
}

void MBotPanelWidget::onForkliftFeedback(const mbot_msgs::ForkliftActionFeedback::ConstPtr& msg) {
  const int phase = msg->feedback.phase;
  QMetaObject::invokeMethod(this, [this, phase] {
    forklift_state_.have_phase = true;
    forklift_state_.phase = phase;
    forklift_state_.goal_active = true;
    forklift_status_time_ = now();
    refresh();
  }, Qt::QueuedConnection);
}

void MBotPanelWidget::onForkliftDone(const std::string& what, const actionlib::SimpleClientGoalState& state,
                                     const mbot_msgs::ForkliftResultConstPtr& result) {
  CallResult r;
  const std::string reason = result && !result->reason.empty() ? result->reason : "";
  if (state == actionlib::SimpleClientGoalState::SUCCEEDED && (!result || result->success)) {
    r = {true, "done"};
  } else if (state == actionlib::SimpleClientGoalState::PREEMPTED || state == actionlib::SimpleClientGoalState::RECALLED) {
    r = {true, "canceled" + (reason.empty() ? std::string() : " (" + reason + ")")};
  } else {
    r = {false, "failed (" + state.toString() + "): " + (reason.empty() ? std::string("no reason given") : reason)};
  }
  const QString label = qs(what);
  QMetaObject::invokeMethod(this, [this, label, r] { showCallResult(label, r); }, Qt::QueuedConnection);
}

// ---- GUI thread ------------------------------------------------------------------------------------

void MBotPanelWidget::refresh() {
  const double t = now();
  localization_.status_age_s = localization_.have_status ? t - localization_time_ : 0.0;
  // slam_mode is latched: it counts while its publisher (slam_node) is there.
  localization_.have_slam_mode = localization_.have_slam_mode && slam_mode_sub_.getNumPublishers() > 0;
  exploration_.age_s = exploration_.have ? t - exploration_time_ : 0.0;
  battery_.age_s = battery_.have ? t - battery_time_ : 0.0;
  link_.age_s = link_.have ? t - link_time_ : 0.0;
  forklift_state_.age_s = forklift_state_.have ? t - forklift_time_ : 0.0;
  if (t - forklift_status_time_ > kStaleAfterS) {  // the action server went away
    forklift_state_.goal_active = false;
    forklift_state_.have_phase = false;
  }
  localization_label_->setText(qs(localizationText(localization_)));
  exploration_label_->setText(qs(explorationText(exploration_)));
  battery_label_->setText(qs(batteryText(battery_)));
  link_label_->setText(qs(linkText(link_)));
  forklift_label_->setText(qs(forkliftText(forklift_state_)));
}

void MBotPanelWidget::setLastError(const QString& source, const QString& text) {
  last_error_label_->setText(QString("[%1] %2: %3").arg(clock(), source, text));
}

void MBotPanelWidget::showCallResult(const QString& what, const CallResult& result) {
  const QString text = what + ": " + qs(result.text);
  last_call_label_->setText(QString("[%1] %2").arg(clock(), text));
  if (!result.ok) setLastError("call", text);
}

void MBotPanelWidget::runCall(CallWorker* worker, const QString& what, std::function<CallResult()> job) {
  last_call_label_->setText(QString("[%1] %2: calling...").arg(clock(), what));
  const bool queued = worker->post([this, what, job = std::move(job)] {
    const CallResult r = job();
    QMetaObject::invokeMethod(this, [this, what, r] { showCallResult(what, r); }, Qt::QueuedConnection);
  });
  if (!queued) showCallResult(what, {false, "the panel is shutting down"});
}

void MBotPanelWidget::startExploration() {
  runCall(worker_.get(), "explore/start", [this] { return callTrigger("explore/start", "explore_node"); });
}

void MBotPanelWidget::stopExploration() {
  runCall(worker_.get(), "explore/stop", [this] { return callTrigger("explore/stop", "explore_node"); });
}

void MBotPanelWidget::stopRobot() {
  runCall(stop_worker_.get(), "stop_robot", [this] { return callTrigger("stop_robot", "robot_control"); });
}

void MBotPanelWidget::globalLocalization() {
  runCall(worker_.get(), "global_localization", [this]() -> CallResult {
    ros::ServiceClient c = nh_.serviceClient<std_srvs::Empty>("global_localization");
    if (!c.waitForExistence(ros::Duration(kServiceWaitS))) {
      return {false, "global_localization is not advertised: is mcl_node running?"};
    }
    std_srvs::Empty srv;
    if (!c.call(srv)) return {false, "the call failed (mcl_node refused it or went away)"};
    return {true, "particles spread over the map's free space"};
  });
}

void MBotPanelWidget::setSlamMode(const QString& mode, const QString& map_file, const QString& initial_pose) {
  mbot_msgs::SetSlamMode srv;
  srv.request.mode = mode.toStdString();
  srv.request.map_file = map_file.toStdString();
  srv.request.initial_pose = initial_pose.trimmed().toStdString();
  runCall(worker_.get(), "set_slam_mode " + mode, [this, srv]() mutable -> CallResult {
    ros::ServiceClient c = nh_.serviceClient<mbot_msgs::SetSlamMode>("set_slam_mode");
    if (!c.waitForExistence(ros::Duration(kServiceWaitS))) {
      return {false, "set_slam_mode is not advertised: is slam_node running?"};
    }
    if (!c.call(srv)) return {false, "the call failed (slam_node refused it or went away)"};
    const std::string& m = srv.response.message;
    return {static_cast<bool>(srv.response.success), m.empty() ? (srv.response.success ? "done" : "failed, no reason given") : m};
  });
}

void MBotPanelWidget::saveMapTo(const QString& path) {
  const std::string p = path.toStdString();
  runCall(worker_.get(), "save_map", [this, p] { return callSaveMap(p); });
}

void MBotPanelWidget::cancelGoal() {
  const bool forklift_active = forklift_state_.goal_active;
  runCall(worker_.get(), "cancel_goal", [this, forklift_active]() -> CallResult {
    std::string forklift_note;
    const bool own_active = forklift_goal_sent_ && !forklift_->getState().isDone();
    if (forklift_active || own_active) {
      forklift_->cancelAllGoals();
      forklift_note = "; forklift goal canceled";
    }
    CallResult r = callTrigger("cancel_goal", "planner_node");
    r.text += forklift_note;
    return r;
  });
}

void MBotPanelWidget::sendForkliftGoal(const mbot_msgs::ForkliftGoal& goal, const std::string& what) {
  runCall(worker_.get(), qs(what), [this, goal, what]() -> CallResult {
    if (!forklift_->waitForServer(ros::Duration(kActionWaitS))) {
      return {false, "the forklift action server is not running: is forklift_node running?"};
    }
    forklift_goal_sent_ = true;
    forklift_->sendGoal(goal, [this, what](const actionlib::SimpleClientGoalState& state,
                                           const mbot_msgs::ForkliftResultConstPtr& result) {
      onForkliftDone(what, state, result);
    });
    return {true, "goal sent"};
  });
}

void MBotPanelWidget::forkliftPick(int tag_id) {
  mbot_msgs::ForkliftGoal goal;
  goal.command = mbot_msgs::ForkliftGoal::PICK;
  goal.tag_id = tag_id;
  sendForkliftGoal(goal, format("forklift PICK tag %d", tag_id));
}

void MBotPanelWidget::forkliftPlace(double x, double y, double yaw) {
  mbot_msgs::ForkliftGoal goal;
  goal.command = mbot_msgs::ForkliftGoal::PLACE;
  goal.place_pose.header.frame_id = "map";
  goal.place_pose.header.stamp = ros::Time(0);
  goal.place_pose.pose.position.x = x;
  goal.place_pose.pose.position.y = y;
  goal.place_pose.pose.orientation.z = std::sin(0.5 * yaw);
  goal.place_pose.pose.orientation.w = std::cos(0.5 * yaw);
  sendForkliftGoal(goal, format("forklift PLACE (%.2f, %.2f, %.2f)", x, y, yaw));
}

void MBotPanelWidget::forkliftSetHeight(double height) {
  mbot_msgs::ForkliftGoal goal;
  goal.command = mbot_msgs::ForkliftGoal::SET_HEIGHT;
  goal.height = static_cast<float>(height);
  sendForkliftGoal(goal, format("forklift SET_HEIGHT %.3f m", height));
}

void MBotPanelWidget::onSaveMapClicked() {
  QString path = QFileDialog::getSaveFileName(this, "Save map", QDir::homePath() + "/map.yaml",
                                              "Map files (*.yaml *.map);;map_server map (*.yaml);;BotLab map (*.map)");
  if (path.isEmpty()) return;
  const QString suffix = QFileInfo(path).suffix();
  if (suffix != "yaml" && suffix != "map") path += ".yaml";
  saveMapTo(path);
}

void MBotPanelWidget::onLocalizeClicked() {
  QMessageBox box(QMessageBox::Question, "Localize on a map",
                  "Switch slam_node to localization only, on which map?", QMessageBox::Cancel, this);
  QPushButton* current = box.addButton("Current map", QMessageBox::AcceptRole);
  QPushButton* file = box.addButton("Map file...", QMessageBox::ActionRole);
  box.exec();
  QString map_file;
  if (box.clickedButton() == file) {
    map_file = QFileDialog::getOpenFileName(this, "Map to localize on", QDir::homePath(),
                                            "Map files (*.yaml *.map);;All files (*)");
    if (map_file.isEmpty()) return;
  } else if (box.clickedButton() != current) {
    return;
  }
  setSlamMode("localization_only", map_file, initial_pose_edit_->text());
}

// ---- worker threads --------------------------------------------------------------------------------

CallResult MBotPanelWidget::callTrigger(const std::string& service, const std::string& node) {
  ros::ServiceClient c = nh_.serviceClient<std_srvs::Trigger>(service);
  if (!c.waitForExistence(ros::Duration(kServiceWaitS))) {
    return {false, service + " is not advertised: is " + node + " running?"};
  }
  std_srvs::Trigger srv;
  if (!c.call(srv)) return {false, "the call failed (" + node + " refused it or went away)"};
  const std::string& m = srv.response.message;
  return {static_cast<bool>(srv.response.success),
          m.empty() ? (srv.response.success ? "done" : "failed, no reason given") : m};
}

CallResult MBotPanelWidget::callSaveMap(const std::string& path) {
  const std::string service = nh_.resolveName("save_map");
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, true)) {
    return {false, "cannot ask the ROS master who offers " + service};
  }
  std::string provider;
  if (payload.getType() == XmlRpc::XmlRpcValue::TypeArray && payload.size() >= 3) {
    XmlRpc::XmlRpcValue& services = payload[2];
    for (int i = 0; i < services.size(); ++i) {
      XmlRpc::XmlRpcValue& entry = services[i];
      if (entry.size() < 2 || static_cast<std::string>(entry[0]) != service || entry[1].size() == 0) continue;
      provider = static_cast<std::string>(entry[1][0]);
    }
  }
  if (provider.empty()) return {false, service + " is not advertised: is slam_node or mapping_node running?"};
  ros::param::set(provider + "/save_path", path);
  CallResult r = callTrigger("save_map", baseName(provider));
  r.text = "(" + provider + ") " + r.text;
  return r;
}

}  // namespace mbot_rviz
