// Owning pointers for MuJoCo's C objects.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace garcia {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }  // frees a model
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }  // frees a data
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;  // owns an mjModel
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;     // owns an mjData

}  // namespace garcia
