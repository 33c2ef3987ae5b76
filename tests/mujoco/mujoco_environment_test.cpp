#include "uavbench/mujoco/mujoco_environment.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/mujoco/locomotion_task.hpp"

namespace uavbench::mujoco {
namespace {

using std::numbers::pi;

// A velocity from the difference of two positions ~1e-2 apart over a
// control step: rounding leaves ~1e-13.
constexpr double kVelocityTolerance = 1e-9;
// Sums of a few squares and products.
constexpr double kRewardTolerance = 1e-15;

// An environment with its observation buffer.
struct Episode {
  explicit Episode(const std::string& task, int max_episode_steps = 1000)
      : env(find_locomotion_task(task), max_episode_steps), observation(env.observation_size()) {}

  void reset(std::uint64_t seed) { env.reset(seed, observation.data()); }
  LocomotionStep step(const std::vector<double>& action) { return env.step(action.data(), observation.data()); }
  void set_state(const std::vector<double>& qpos, const std::vector<double>& qvel) {
    env.set_state(qpos.data(), qvel.data(), observation.data());
  }
  std::vector<double> qpos() const { return {env.data().qpos, env.data().qpos + env.model().nq}; }
  std::vector<double> qvel() const { return {env.data().qvel, env.data().qvel + env.model().nv}; }
  std::vector<double> qpos0() const { return {env.model().qpos0, env.model().qpos0 + env.model().nq}; }
  std::vector<double> zero_action() const { return std::vector<double>(env.action_size(), 0.0); }

  MujocoEnvironment env;
  std::vector<double> observation;
};

// mjData of the environment's model, apart from the environment's own: for
// asking a task about states that stepping would never reach.
using DataPointer = std::unique_ptr<mjData, decltype(&mj_deleteData)>;
DataPointer fresh_data(const mjModel& model) {
  DataPointer data(mj_makeData(&model), &mj_deleteData);
  mj_resetData(&model, data.get());
  return data;
}

const std::vector<std::string> kTasks = {"hopper", "walker2d", "halfcheetah", "ant"};

// A scripted action sequence, the same for every run of a test.
std::vector<double> scripted_action(int action_size, int step) {
  std::vector<double> action(action_size);
  for (int i = 0; i < action_size; ++i) action[i] = 0.8 * std::sin(0.3 * step + 1.7 * i);
  return action;
}

// A drifting start: lifted clear of the floor, joints at rest inside their
// limits, moving forward at 1.5 m/s. With no horizontal force and no joint
// moving, one control step must report exactly that speed.
struct Drift {
  std::string task;
  double healthy_reward;  // what Gymnasium pays in this state
  bool terminated;
};

std::vector<double> drifting_qpos(const Episode& episode) {
  std::vector<double> qpos = episode.qpos0();
  const std::string name = episode.env.task().name();
  if (name == "hopper" || name == "walker2d") qpos[1] += 0.5;  // the torso 1.75 m up
  if (name == "halfcheetah") qpos[1] = 1.0;                     // 1 m above its start
  if (name == "ant") {
    qpos[2] = 1.25;  // too high to be healthy: Ant-v4 pays the healthy reward anyway
    // Ankles inside their limits (qpos0 has them at 0, outside 30..70 degrees).
    const double ankle = 50.0 * pi / 180.0;
    qpos[8] = ankle;
    qpos[10] = -ankle;
    qpos[12] = -ankle;
    qpos[14] = ankle;
  }
  return qpos;
}

TEST(MujocoEnvironmentTest, ForwardRewardOfADriftingBodyIsItsForwardSpeed) {
  const std::vector<Drift> drifts = {
      {"hopper", 1.0, false}, {"walker2d", 1.0, false}, {"halfcheetah", 0.0, false}, {"ant", 1.0, true}};
  for (const Drift& drift : drifts) {
    SCOPED_TRACE(drift.task);
    Episode episode(drift.task);
    episode.reset(0);
    std::vector<double> qvel(episode.env.model().nv, 0.0);
    qvel[0] = 1.5;
    episode.set_state(drifting_qpos(episode), qvel);

    const LocomotionStep step = episode.step(episode.zero_action());
    EXPECT_NEAR(step.forward_velocity, 1.5, kVelocityTolerance);
    EXPECT_NEAR(step.terms.forward, 1.5, kVelocityTolerance);  // forward_reward_weight 1
    EXPECT_EQ(step.terms.healthy, drift.healthy_reward);
    EXPECT_EQ(step.terms.control_cost, 0.0);
    EXPECT_EQ(step.terms.contact_cost, 0.0);
    EXPECT_EQ(step.terminated, drift.terminated);
    EXPECT_EQ(step.reward, step.terms.total());
  }
}

TEST(MujocoEnvironmentTest, RewardTermsMatchAHandComputationFromTheData) {
  // Gymnasium's ctrl_cost_weight of each task, and whether it pays a
  // healthy reward.
  struct Weights {
    std::string task;
    double control_cost_weight, healthy_reward;
  };
  const std::vector<Weights> weights = {
      {"hopper", 1e-3, 1.0}, {"walker2d", 1e-3, 1.0}, {"halfcheetah", 0.1, 0.0}, {"ant", 0.5, 1.0}};
  const std::vector<double> all_actions = {0.5, -0.25, 0.75, -1.0, 0.1, 0.3, -0.6, 0.9};
  for (const Weights& w : weights) {
    SCOPED_TRACE(w.task);
    Episode episode(w.task);
    episode.reset(11);
    const std::vector<double> action(all_actions.begin(), all_actions.begin() + episode.env.action_size());
    // The forward position by hand: the root's x slide, or for Ant the
    // torso body's frame.
    const int torso = mj_name2id(&episode.env.model(), mjOBJ_BODY, "torso");
    auto forward_position = [&] {
      return w.task == "ant" ? episode.env.data().xpos[3 * torso] : episode.env.data().qpos[0];
    };
    const double before = forward_position();
    const LocomotionStep step = episode.step(action);
    const double after = forward_position();

    double squares = 0.0;
    for (double a : action) squares += a * a;
    const double velocity = (after - before) / episode.env.control_timestep();
    // The same positions and the same division: equal to the bit.
    EXPECT_EQ(step.forward_velocity, velocity);
    EXPECT_EQ(step.terms.forward, velocity);
    EXPECT_NEAR(step.terms.control_cost, w.control_cost_weight * squares, kRewardTolerance);
    EXPECT_EQ(step.terms.healthy, w.healthy_reward);
    EXPECT_EQ(step.terms.contact_cost, 0.0);
    EXPECT_NEAR(step.reward, velocity + w.healthy_reward - w.control_cost_weight * squares, 1e-12);
    if (w.task == "ant") {
      // Gymnasium's torso position is data.xpos as mj_step leaves it: from
      // the last RK4 stage, close to the final qpos but not equal to it.
      EXPECT_NEAR(after, episode.env.data().qpos[0], 1e-4);
    }
  }
}

TEST(MujocoEnvironmentTest, AHopperStartedLyingDownTerminatesOnItsFirstStep) {
  Episode episode("hopper");
  episode.reset(0);
  std::vector<double> qpos = episode.qpos0();
  qpos[1] = 0.3;       // torso centre 0.3 m up
  qpos[2] = pi / 2.0;  // pitched flat
  episode.set_state(qpos, std::vector<double>(6, 0.0));
  const LocomotionStep step = episode.step(episode.zero_action());
  EXPECT_TRUE(step.terminated);
  EXPECT_FALSE(step.truncated);
  EXPECT_EQ(step.terms.healthy, 1.0);  // terminate_when_unhealthy: the last step is paid too
  EXPECT_THROW(episode.step(episode.zero_action()), std::logic_error);
}

TEST(MujocoEnvironmentTest, AHopperPushedOverTerminatesWhenItsPitchLeavesTheHealthyRange) {
  Episode episode("hopper");
  episode.reset(0);
  std::vector<double> qvel = episode.qvel();
  qvel[2] = 3.0;  // a shove about the pitch axis, rad/s
  episode.set_state(episode.qpos(), qvel);
  int steps = 0;
  bool terminated = false;
  while (!terminated && steps < 100) {
    const LocomotionStep step = episode.step(episode.zero_action());
    terminated = step.terminated;
    ++steps;
    const double z = episode.env.data().qpos[1];
    const double pitch = episode.env.data().qpos[2];
    const bool upright = z > 0.7 && std::abs(pitch) < 0.2;
    EXPECT_EQ(terminated, !upright) << "step " << steps << " z " << z << " pitch " << pitch;
  }
  EXPECT_TRUE(terminated);
  EXPECT_GT(steps, 1);  // it takes a few steps to tip over
}

TEST(MujocoEnvironmentTest, HopperHealthIsGymnasiumsStrictRanges) {
  const MujocoEnvironment env(find_locomotion_task("hopper"));
  const LocomotionTask& task = env.task();
  const DataPointer data = fresh_data(env.model());
  auto terminated_with = [&](auto change) {
    mj_resetData(&env.model(), data.get());
    change(*data);
    return task.terminated(env.model(), *data);
  };
  EXPECT_FALSE(terminated_with([](mjData&) {}));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[1] = 0.7; }));  // z > 0.7, strictly
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qpos[1] = 0.7000001; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[2] = 0.2; }));  // |pitch| < 0.2, strictly
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[2] = -0.2; }));
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qpos[2] = -0.199; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qvel[0] = 100.0; }));  // all of qvel within +-100
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qvel[5] = -99.9; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[4] = -100.0; }));  // qpos[2:] within +-100
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qpos[0] = 1000.0; }));  // the distance run is not bounded
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[3] = std::nan(""); }));
}

TEST(MujocoEnvironmentTest, Walker2dHealthIsItsHeightBandAndPitchOnly) {
  const MujocoEnvironment env(find_locomotion_task("walker2d"));
  const DataPointer data = fresh_data(env.model());
  auto terminated_with = [&](auto change) {
    mj_resetData(&env.model(), data.get());
    change(*data);
    return env.task().terminated(env.model(), *data);
  };
  EXPECT_FALSE(terminated_with([](mjData&) {}));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[1] = 0.8; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[1] = 2.0; }));
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qpos[1] = 1.99; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[2] = 1.0; }));
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qpos[2] = -0.99; }));
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qvel[4] = 1000.0; }));  // no bound on the rest
}

TEST(MujocoEnvironmentTest, AntHealthIsAFiniteStateWithTheTorsoHeightInAClosedRange) {
  const MujocoEnvironment env(find_locomotion_task("ant"));
  const DataPointer data = fresh_data(env.model());
  auto terminated_with = [&](auto change) {
    mj_resetData(&env.model(), data.get());
    change(*data);
    return env.task().terminated(env.model(), *data);
  };
  EXPECT_FALSE(terminated_with([](mjData&) {}));
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qpos[2] = 0.2; }));  // both ends healthy
  EXPECT_FALSE(terminated_with([](mjData& d) { d.qpos[2] = 1.0; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[2] = 0.2 - 1e-9; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[2] = 1.0 + 1e-9; }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qvel[9] = std::numeric_limits<double>::infinity(); }));
  EXPECT_TRUE(terminated_with([](mjData& d) { d.qpos[12] = std::nan(""); }));
}

TEST(MujocoEnvironmentTest, HalfCheetahNeverTerminatesEvenOnItsBack) {
  const MujocoEnvironment probe(find_locomotion_task("halfcheetah"));
  const DataPointer data = fresh_data(probe.model());
  data->qpos[1] = std::nan("");
  EXPECT_FALSE(probe.task().terminated(probe.model(), *data));

  Episode episode("halfcheetah");
  episode.reset(0);
  std::vector<double> qpos = episode.qpos0();
  qpos[2] = pi;  // upside down
  episode.set_state(qpos, episode.qvel());
  for (int t = 0; t < 1000; ++t) {
    const LocomotionStep step = episode.step(scripted_action(6, t));
    ASSERT_FALSE(step.terminated) << "step " << t;
    EXPECT_EQ(step.truncated, t == 999) << "step " << t;
  }
}

TEST(MujocoEnvironmentTest, AnEpisodeIsTruncatedAtTheStepLimitAndCannotBeSteppedOn) {
  Episode episode("halfcheetah", 5);
  EXPECT_THROW(episode.step(episode.zero_action()), std::logic_error);  // before any reset
  episode.reset(3);
  for (int t = 1; t <= 5; ++t) {
    const LocomotionStep step = episode.step(episode.zero_action());
    EXPECT_FALSE(step.terminated);
    EXPECT_EQ(step.truncated, t == 5) << "step " << t;
    EXPECT_EQ(episode.env.steps(), t);
  }
  EXPECT_THROW(episode.step(episode.zero_action()), std::logic_error);
  EXPECT_THROW(episode.set_state(episode.qpos(), episode.qvel()), std::logic_error);
  episode.reset(3);  // a new episode starts the count again
  EXPECT_EQ(episode.env.steps(), 0);
  EXPECT_FALSE(episode.step(episode.zero_action()).truncated);
}

TEST(MujocoEnvironmentTest, ATerminalAtTheStepLimitIsATerminalNotATruncation) {
  Episode episode("hopper", 1);
  episode.reset(0);
  std::vector<double> qpos = episode.qpos0();
  qpos[1] = 0.3;
  qpos[2] = pi / 2.0;
  episode.set_state(qpos, std::vector<double>(6, 0.0));
  const LocomotionStep step = episode.step(episode.zero_action());
  EXPECT_TRUE(step.terminated);
  EXPECT_FALSE(step.truncated);
}

TEST(MujocoEnvironmentTest, TheSameSeedGivesBitIdenticalEpisodesAndAnotherSeedAnother) {
  for (const std::string& task : kTasks) {
    SCOPED_TRACE(task);
    Episode first(task), second(task);
    first.reset(1234);
    second.reset(1234);
    EXPECT_EQ(first.observation, second.observation);
    std::uint64_t seed = 1234;
    for (int t = 0; t < 100; ++t) {
      const std::vector<double> action = scripted_action(first.env.action_size(), t);
      const LocomotionStep a = first.step(action);
      const LocomotionStep b = second.step(action);
      ASSERT_EQ(first.observation, second.observation) << "step " << t;
      ASSERT_EQ(a.reward, b.reward) << "step " << t;
      ASSERT_EQ(a.terminated, b.terminated) << "step " << t;
      if (a.terminated) {
        first.reset(++seed);
        second.reset(seed);
      }
    }
    // Another seed, another start; the same seed again, the first start.
    Episode other(task);
    other.reset(1235);
    first.reset(1234);
    second.reset(1234);
    EXPECT_NE(other.observation, first.observation);
    EXPECT_EQ(first.observation, second.observation);
  }
}

TEST(MujocoEnvironmentTest, HopperAndWalkerResetNoiseIsUniformWithinFiveThousandths) {
  constexpr double kScale = 5e-3;
  for (const std::string& task : std::vector<std::string>{"hopper", "walker2d"}) {
    SCOPED_TRACE(task);
    Episode episode(task);
    const std::vector<double> qpos0 = episode.qpos0();
    double widest = 0.0;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      episode.reset(seed);
      const std::vector<double> qpos = episode.qpos(), qvel = episode.qvel();
      for (std::size_t i = 0; i < qpos.size(); ++i) {
        ASSERT_LE(std::abs(qpos[i] - qpos0[i]), kScale) << "qpos " << i;
        widest = std::max(widest, std::abs(qpos[i] - qpos0[i]));
      }
      for (std::size_t i = 0; i < qvel.size(); ++i) {
        ASSERT_LE(std::abs(qvel[i]), kScale) << "qvel " << i;
        widest = std::max(widest, std::abs(qvel[i]));
      }
      // The observation is the noisy state without x.
      ASSERT_EQ(episode.observation[0], qpos[1]);
      ASSERT_EQ(episode.observation.back(), qvel.back());
    }
    EXPECT_GT(widest, 0.95 * kScale);  // the noise uses its whole range
  }
}

TEST(MujocoEnvironmentTest, CheetahAndAntResetNoiseIsUniformOnPositionsAndGaussianOnVelocities) {
  constexpr double kScale = 0.1;
  for (const std::string& task : std::vector<std::string>{"halfcheetah", "ant"}) {
    SCOPED_TRACE(task);
    Episode episode(task);
    const std::vector<double> qpos0 = episode.qpos0();
    double widest = 0.0, sum = 0.0, square_sum = 0.0;
    int count = 0;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      episode.reset(seed);
      const std::vector<double> qpos = episode.qpos();
      for (std::size_t i = 0; i < qpos.size(); ++i) {
        // The Ant's quaternion (qpos[3:7]) gets the noise too, and then
        // mj_forward normalises it.
        if (task == "ant" && i >= 3 && i < 7) continue;
        ASSERT_LE(std::abs(qpos[i] - qpos0[i]), kScale) << "qpos " << i;
        widest = std::max(widest, std::abs(qpos[i] - qpos0[i]));
      }
      if (task == "ant") {
        const double norm = std::sqrt(qpos[3] * qpos[3] + qpos[4] * qpos[4] + qpos[5] * qpos[5] + qpos[6] * qpos[6]);
        ASSERT_NEAR(norm, 1.0, 1e-12);
        ASSERT_LE(std::abs(qpos[4]), 2.0 * kScale);  // a small tilt: a noise of at most 0.1 per number
      }
      for (double v : episode.qvel()) {
        sum += v;
        square_sum += v * v;
        ++count;
      }
      ASSERT_EQ(episode.observation[0], qpos[task == "ant" ? 2 : 1]);  // x (and Ant's y) left out
    }
    EXPECT_GT(widest, 0.95 * kScale);
    // 2700 (cheetah) or 4200 (ant) normal draws: bounds of about five
    // standard errors on the mean and the standard deviation.
    const double mean = sum / count;
    const double deviation = std::sqrt(square_sum / count - mean * mean);
    EXPECT_NEAR(mean, 0.0, 5.0 * kScale / std::sqrt(count));
    EXPECT_NEAR(deviation, kScale, 5.0 * kScale / std::sqrt(2.0 * count));
  }
}

TEST(MujocoEnvironmentTest, ActionsOutsideTheUnitBoxAreClipped) {
  for (const std::string& task : kTasks) {
    SCOPED_TRACE(task);
    Episode wild(task), tame(task);
    wild.reset(5);
    tame.reset(5);
    std::vector<double> out_of_range(wild.env.action_size()), clipped(wild.env.action_size());
    for (int i = 0; i < wild.env.action_size(); ++i) {
      out_of_range[i] = (i % 3 == 0) ? 4.0 : (i % 3 == 1) ? -2.5 : 0.25;
      clipped[i] = (i % 3 == 0) ? 1.0 : (i % 3 == 1) ? -1.0 : 0.25;
    }
    const LocomotionStep a = wild.step(out_of_range);
    const LocomotionStep b = tame.step(clipped);
    EXPECT_EQ(wild.observation, tame.observation);
    EXPECT_EQ(a.reward, b.reward);
    EXPECT_EQ(a.terms.control_cost, b.terms.control_cost);
    for (int i = 0; i < wild.env.action_size(); ++i) EXPECT_EQ(wild.env.data().ctrl[i], clipped[i]);
  }
}

TEST(MujocoEnvironmentTest, NonFiniteActionsAreRefused) {
  Episode episode("ant");
  episode.reset(0);
  std::vector<double> action = episode.zero_action();
  action[3] = std::nan("");
  EXPECT_THROW(episode.step(action), InputError);
  action[3] = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(episode.step(action), InputError);
  EXPECT_NO_THROW(episode.step(episode.zero_action()));  // the episode goes on
}

TEST(MujocoEnvironmentTest, HopperObservationLeavesOutXAndClipsVelocitiesAtTen) {
  Episode hopper("hopper");
  hopper.reset(0);
  std::vector<double> qpos = hopper.qpos0();
  qpos[0] = 7.0;
  std::vector<double> qvel(6, 0.0);
  qvel[0] = 12.0;
  qvel[3] = -30.0;
  hopper.set_state(qpos, qvel);
  const std::vector<double> expected = {qpos[1], qpos[2], qpos[3], qpos[4], qpos[5], 10.0, 0, 0, -10.0, 0, 0};
  EXPECT_EQ(hopper.observation, expected);

  // HalfCheetah's velocities are not clipped.
  Episode cheetah("halfcheetah");
  cheetah.reset(0);
  std::vector<double> cheetah_qvel(9, 0.0);
  cheetah_qvel[0] = 12.0;
  cheetah.set_state(cheetah.qpos0(), cheetah_qvel);
  EXPECT_EQ(cheetah.observation[8], 12.0);
}

class TaskWithModel final : public LocomotionTask {
 public:
  explicit TaskWithModel(std::string xml) : xml_(std::move(xml)) {}
  std::string name() const override { return "test"; }
  std::string gymnasium_id() const override { return "none"; }
  std::string model_xml() const override { return xml_; }
  int frame_skip() const override { return 1; }
  int observation_size() const override { return 0; }
  void reset_state(const mjModel&, mjData&, std::mt19937_64&) const override {}
  void observe(const mjModel&, const mjData&, double*) const override {}
  double forward_position(const mjModel&, const mjData&) const override { return 0.0; }
  RewardTerms reward(const mjModel&, const mjData&, double, const double*) const override { return {}; }
  bool terminated(const mjModel&, const mjData&) const override { return false; }

 private:
  std::string xml_;
};

TEST(MujocoEnvironmentTest, AModelThatDoesNotCompileIsOneLineWithMujocosMessage) {
  const TaskWithModel broken("<mujoco><worldbody><body><geom type=\"sphere\" size=\"0.1\"/></body>\n</worldbody>");
  try {
    MujocoEnvironment env(broken);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("mujoco model 'test.xml': does not compile: ", 0), 0u) << message;
    EXPECT_GT(message.size(), std::string("mujoco model 'test.xml': does not compile: ").size() + 5) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(MujocoEnvironmentTest, AnActuatorWithoutAControlRangeIsRefused) {
  const TaskWithModel unbounded(
      "<mujoco><worldbody><body><joint name=\"hinge\" type=\"hinge\"/><geom type=\"sphere\" size=\"0.1\"/>"
      "</body></worldbody><actuator><motor joint=\"hinge\" ctrllimited=\"false\"/></actuator></mujoco>");
  EXPECT_THROW(
      {
        try {
          MujocoEnvironment env(unbounded);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("actuator 0 has no control range"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

TEST(MujocoEnvironmentTest, AStepLimitBelowOneIsAnInputError) {
  EXPECT_THROW(MujocoEnvironment(find_locomotion_task("hopper"), 0), InputError);
}

}  // namespace
}  // namespace uavbench::mujoco
