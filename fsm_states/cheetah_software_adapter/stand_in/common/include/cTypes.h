// Stand-in for Cheetah-Software common/include/cTypes.h (the integer aliases the adapter's headers use).
#ifndef PROJECT_CTYPES_H
#define PROJECT_CTYPES_H
#include <cstdint>
typedef int64_t s64;
typedef int32_t s32;
typedef uint64_t u64;
typedef uint32_t u32;
#endif  // PROJECT_CTYPES_H
