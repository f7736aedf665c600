// The rostests' one wait: polls pred() (the subscriptions spin in the background) until it
// holds or `seconds` of wall time have passed (wall time: the tests also run under sim time).
#pragma once
#include <ros/ros.h>

template <class Pred>
bool waitFor(Pred pred, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < end) {
    if (pred()) return true;
    ros::WallDuration(0.02).sleep();
  }
  return pred();
}
