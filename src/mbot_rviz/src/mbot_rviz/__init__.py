"""mbot_rviz's Python side: helpers for the tests that look at rviz (mbot_rviz.screen)."""
