// Stand-in for Cheetah-Software user/MIT_Controller/FSM_States/TransitionData.h.
#ifndef TRANSITIONDATA_H
#define TRANSITIONDATA_H
#include "cppTypes.h"

template <typename T>
struct TransitionData {
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
  TransitionData() { zero(); }
  void zero() {
    done = false;
    t0 = tCurrent = tDuration = 0;
    comState0 = comState = qJoints0 = qJoints = Vec12<T>::Zero();
    pFoot0 = pFoot = Mat34<T>::Zero();
  }
  bool done = false;
  T t0, tCurrent, tDuration;
  Vec12<T> comState0, qJoints0;
  Mat34<T> pFoot0;
  Vec12<T> comState, qJoints;
  Mat34<T> pFoot;
};
#endif  // TRANSITIONDATA_H
