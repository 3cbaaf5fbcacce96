// Owning handles for MuJoCo 2.2.2 models and data, MJCF loading with clear errors, and
// MuJoCo's error/warning hooks (the default error handler waits for Enter; ours throws).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace aimpc::sim {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Thrown for MuJoCo fatal errors and unusable model files.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs mju_user_error (throws MujocoError) and mju_user_warning (records the last message,
// printed by callers). Idempotent, thread-safe.
void installMujocoHandlers();
// The text of the last MuJoCo warning on this thread ("" when none).
std::string lastMujocoWarning();

// Loads an MJCF file; throws MujocoError("cannot load MJCF '<path>': <MuJoCo's message>").
MjModelPtr loadModel(const std::string& path);
MjDataPtr makeData(const mjModel* model);

// Absolute paths of the shipped models (models/ in the source tree, or $AIMPC_MODELS_DIR).
std::string modelsDirectory();
std::string planningModelPath();  // models/planning/ballbot.xml
std::string truthModelPath();     // models/truth/ballbot.xml

// Names the first nonzero mjData warning ("" when none), e.g. "mjWARN_BADQACC (time 1.2 s)".
std::string activeWarning(const mjData* data);

}  // namespace aimpc::sim
