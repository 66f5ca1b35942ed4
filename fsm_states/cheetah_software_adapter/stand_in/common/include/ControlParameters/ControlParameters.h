// Stand-in for Cheetah-Software common/include/ControlParameters/ControlParameters.h: the two macros the
// parameter classes are written with. In the real tree DECLARE_PARAMETER also registers the value with the
// parameter collection (set from the YAML files and the GUI); here it only declares the member.
#ifndef PROJECT_CONTROLPARAMETERS_H
#define PROJECT_CONTROLPARAMETERS_H
#include <string>

#include "cppTypes.h"

class ControlParameter {
 public:
  explicit ControlParameter(const char* name) : _name(name) {}
  std::string _name;
};

class ControlParameters {
 public:
  explicit ControlParameters(const std::string& name) : _name(name) {}
  std::string _name;
};

#define DECLARE_PARAMETER(type, name) \
  type name{};                        \
  ControlParameter param_##name;
#define INIT_PARAMETER(name) param_##name(#name)
#endif  // PROJECT_CONTROLPARAMETERS_H
