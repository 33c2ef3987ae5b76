#include "uavbench/mujoco/mujoco_environment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "uavbench/core/error.hpp"

namespace uavbench::mujoco {
namespace {

// mjVFS holds 2000 file names of 1000 bytes: about 2 MB, too much for the
// stack, so it lives on the heap, and mj_deleteVFS frees the files in it.
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// MuJoCo's messages may span lines ("Error: ...\nElement 'x', line 3"); an
// error here is one line.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// The task's MJCF text compiled from memory: a virtual file named after the
// task, so that MuJoCo's messages name it.
mjModel* compile_model(const LocomotionTask& task) {
  const std::string file_name = task.name() + ".xml";
  const std::string xml = task.model_xml();
  const std::string where = "mujoco model '" + file_name + "'";

  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), file_name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error(where + ": cannot make its file in MuJoCo's virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), file_name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());

  char error[1000] = "";
  mjModel* model = mj_loadXML(file_name.c_str(), vfs.get(), error, sizeof error);
  if (!model) throw std::runtime_error(where + ": does not compile: " + one_line(error));
  return model;
}

// MuJoCo's default prints a warning to stdout and appends it to
// MUJOCO_LOG.TXT in the working directory: a suite's cell directories and a
// command's JSON on stdout would collect them. One line on stderr instead.
void warn_on_stderr(const char* message) {
  std::fprintf(stderr, "mujoco: warning: %s\n", one_line(message).c_str());
}

}  // namespace

MujocoEnvironment::MujocoEnvironment(const LocomotionTask& task, int max_episode_steps)
    : task_(task), max_episode_steps_(max_episode_steps) {
  if (max_episode_steps <= 0) {
    throw InputError("max_episode_steps: must be > 0, got " + std::to_string(max_episode_steps));
  }
  mju_user_warning = warn_on_stderr;
  model_ = compile_model(task_);
  // The action in [-1, 1] is mapped onto [low, high]: a range is needed.
  for (int i = 0; i < model_->nu; ++i) {
    const double low = model_->actuator_ctrlrange[2 * i];
    const double high = model_->actuator_ctrlrange[2 * i + 1];
    if (!model_->actuator_ctrllimited[i] || !(low < high)) {
      mj_deleteModel(model_);
      throw std::runtime_error("mujoco model '" + task_.name() + ".xml': actuator " + std::to_string(i) +
                               " has no control range (ctrllimited with ctrlrange low < high)");
    }
  }
  data_ = mj_makeData(model_);
  if (!data_) {
    mj_deleteModel(model_);
    throw std::runtime_error("mujoco model '" + task_.name() + ".xml': cannot allocate its mjData");
  }
}

MujocoEnvironment::~MujocoEnvironment() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

int MujocoEnvironment::observation_size() const { return task_.observation_size(); }

int MujocoEnvironment::action_size() const { return model_->nu; }

double MujocoEnvironment::control_timestep() const { return task_.frame_skip() * model_->opt.timestep; }

void MujocoEnvironment::reset(std::uint64_t seed, double* observation) {
  // Gymnasium's reset: mj_resetData, then the task's noise on the initial
  // state, then mj_forward (its set_state).
  random_.seed(seed);
  mj_resetData(model_, data_);
  task_.reset_state(*model_, *data_, random_);
  mj_forward(model_, data_);
  steps_ = 0;
  ended_ = false;
  task_.observe(*model_, *data_, observation);
}

LocomotionStep MujocoEnvironment::step(const double* action, double* observation) {
  if (ended_) {
    throw std::logic_error(task_.name() + ": step() on an episode that has ended (or before reset())");
  }
  // The controls are written straight into data->ctrl: nothing allocated.
  for (int i = 0; i < model_->nu; ++i) {
    if (!std::isfinite(action[i])) {
      throw InputError(task_.name() + ": action[" + std::to_string(i) + "] is not finite");
    }
  }
  for (int i = 0; i < model_->nu; ++i) {
    const double low = model_->actuator_ctrlrange[2 * i];
    const double high = model_->actuator_ctrlrange[2 * i + 1];
    const double clipped = std::clamp(action[i], -1.0, 1.0);
    data_->ctrl[i] = low + 0.5 * (clipped + 1.0) * (high - low);
  }

  const double position_before = task_.forward_position(*model_, *data_);
  for (int k = 0; k < task_.frame_skip(); ++k) mj_step(model_, data_);
  const double position_after = task_.forward_position(*model_, *data_);

  LocomotionStep result;
  result.forward_velocity = (position_after - position_before) / control_timestep();
  // The controls as applied: Gymnasium's action, whose range is the
  // actuators' (docs/mujoco.md, "The four tasks").
  result.terms = task_.reward(*model_, *data_, result.forward_velocity, data_->ctrl);
  result.reward = result.terms.total();
  result.terminated = task_.terminated(*model_, *data_);
  ++steps_;
  // Gymnasium's TimeLimit: an episode cut at the limit is truncated, and a
  // critic bootstraps from its last state; a terminal at the same step wins.
  result.truncated = !result.terminated && steps_ >= max_episode_steps_;
  ended_ = result.terminated || result.truncated;
  task_.observe(*model_, *data_, observation);
  return result;
}

void MujocoEnvironment::set_state(const double* qpos, const double* qvel, double* observation) {
  if (ended_) throw std::logic_error(task_.name() + ": set_state() without an episode in progress");
  std::copy(qpos, qpos + model_->nq, data_->qpos);
  std::copy(qvel, qvel + model_->nv, data_->qvel);
  mj_forward(model_, data_);
  task_.observe(*model_, *data_, observation);
}

}  // namespace uavbench::mujoco
