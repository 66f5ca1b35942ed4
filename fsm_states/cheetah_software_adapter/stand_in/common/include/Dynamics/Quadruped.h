// Stand-in for Cheetah-Software common/include/Dynamics/Quadruped.h: only the robot type (the adapter uses
// our own robot model, jump::RobotModel).
#ifndef LIBBIOMIMETICS_QUADRUPED_H
#define LIBBIOMIMETICS_QUADRUPED_H
#include "cppTypes.h"

template <typename T>
class Quadruped {
 public:
  RobotType _robotType = RobotType::MINI_CHEETAH;
};
#endif  // LIBBIOMIMETICS_QUADRUPED_H
