// Stand-in for Cheetah-Software user/MIT_Controller/FSM_States/ControlFSMData.h: the same members; the ones
// the adapter does not touch point to incomplete types.
#ifndef CONTROLFSMDATA_H
#define CONTROLFSMDATA_H
#include <ControlParameters/RobotParameters.h>
#include <MIT_UserParameters.h>

#include "Controllers/LegController.h"
#include "Controllers/StateEstimatorContainer.h"
#include "Dynamics/Quadruped.h"

template <typename T>
class GaitScheduler;
template <typename T>
struct DesiredStateCommand;
struct VisualizationData;

template <typename T>
struct ControlFSMData {
  Quadruped<T>* _quadruped;
  StateEstimatorContainer<T>* _stateEstimator;
  LegController<T>* _legController;
  GaitScheduler<T>* _gaitScheduler;
  DesiredStateCommand<T>* _desiredStateCommand;
  RobotControlParameters* controlParameters;
  MIT_UserParameters* userParameters;
  VisualizationData* visualizationData;
};
#endif  // CONTROLFSMDATA_H
