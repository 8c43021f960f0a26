// MBotPanel (mbot_rviz/MBotPanel): the rviz panel; it only owns an MBotPanelWidget.
#pragma once

#include <rviz/panel.h>

namespace mbot_rviz {

class MBotPanelWidget;

class MBotPanel : public rviz::Panel {
  Q_OBJECT

 public:
  explicit MBotPanel(QWidget* parent = nullptr);
  ~MBotPanel() override;

 private:
  MBotPanelWidget* widget_ = nullptr;
};

}  // namespace mbot_rviz
