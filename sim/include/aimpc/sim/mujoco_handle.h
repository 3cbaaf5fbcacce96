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

// The folder `sub` (models, config, scripts) of the shipped data, found at run time, never from
// a compiled-in path, in this order:
//   1. $<env_var> when set and non-empty (e.g. AIMPC_MODELS_DIR), used as is;
//   2. $AIMPC_DATA_DIR/<sub> when AIMPC_DATA_DIR (an install's share/aimpc folder) is set;
//   3. <prefix>/share/aimpc/<sub> where it exists, <prefix> being the folder above the one that
//      holds libaimpc_sim (dladdr; also two above for a multiarch lib/<triplet>), then the
//      folder above the executable's (/proc/self/exe; for static builds).
// The build tree has the install's layout (build/lib, build/bin, build/share/aimpc/* linking to
// the source folders), so build/bin/aimpc and the tests find the data as an install does.
// Throws std::runtime_error naming every place tried and the variables to set.
std::string findDataDirectory(const std::string& sub, const std::string& env_var);
// The shipped MJCF models: findDataDirectory("models", "AIMPC_MODELS_DIR").
std::string modelsDirectory();
std::string planningModelPath();  // models/planning/ballbot.xml
std::string truthModelPath();     // models/truth/ballbot.xml

// The id of joint `name` of `type` (mjJNT_*); throws MujocoError("truth model: joint 'name' is
// missing" / "has the wrong type").
int requireJoint(const mjModel* m, const std::string& name, int type);

// Names the first nonzero mjData warning ("" when none), e.g. "mjWARN_BADQACC (time 1.2 s)".
std::string activeWarning(const mjData* data);

}  // namespace aimpc::sim
