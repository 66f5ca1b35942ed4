// Stand-in for Cheetah-Software common/include/cppTypes.h: the Eigen aliases by their Cheetah-Software names.
#ifndef PROJECT_CPPTYPES_H
#define PROJECT_CPPTYPES_H
#include <eigen3/Eigen/Dense>

#include "cTypes.h"

template <typename T>
using RotMat = typename Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vec3 = typename Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec4 = typename Eigen::Matrix<T, 4, 1>;
template <typename T>
using Vec12 = Eigen::Matrix<T, 12, 1>;
template <typename T>
using Mat3 = typename Eigen::Matrix<T, 3, 3>;
template <typename T>
using Mat34 = Eigen::Matrix<T, 3, 4>;
// Cheetah-Software quaternions are 4-vectors (w, x, y, z).
template <typename T>
using Quat = typename Eigen::Matrix<T, 4, 1>;

enum class RobotType { CHEETAH_3, MINI_CHEETAH };
#endif  // PROJECT_CPPTYPES_H
