// Our MJCF models against the published parameters of Gymnasium's -v4
// models (docs/mujoco.md, "Where the numbers come from").
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "uavbench/mujoco/locomotion_task.hpp"
#include "uavbench/mujoco/mujoco_environment.hpp"

namespace uavbench::mujoco {
namespace {

using std::numbers::pi;

// Masses are sums of a handful of products: they agree to rounding.
constexpr double kMassRelativeTolerance = 1e-12;
constexpr double kDegree = pi / 180.0;
// Angles given in degrees in the XML are converted by MuJoCo in float64.
constexpr double kAngleTolerance = 1e-12;

// MuJoCo's volumes (the ones Gymnasium's models are compiled with): a
// capsule of radius r and half-length h is a cylinder of length 2h with two
// half-spheres, pi r^2 2h + 4/3 pi r^3.
double capsule_volume(double radius, double half_length) {
  return pi * radius * radius * 2.0 * half_length + 4.0 / 3.0 * pi * radius * radius * radius;
}
double sphere_volume(double radius) { return 4.0 / 3.0 * pi * radius * radius * radius; }

double total_mass(const mjModel& model) {
  double mass = 0.0;
  for (int b = 0; b < model.nbody; ++b) mass += model.body_mass[b];
  return mass;
}

int joint(const mjModel& model, const char* name) {
  const int id = mj_name2id(&model, mjOBJ_JOINT, name);
  EXPECT_GE(id, 0) << name;
  return id;
}

int geom(const mjModel& model, const char* name) {
  const int id = mj_name2id(&model, mjOBJ_GEOM, name);
  EXPECT_GE(id, 0) << name;
  return id;
}

struct ModelFacts {
  std::string task;
  int nq, nv, nu, observation_size, frame_skip;
  double timestep;
  int integrator;
  std::vector<double> gears;  // in the actuators' order
  double total_mass;
};

// Gymnasium's -v4 models and environments (hopper.xml, walker2d.xml,
// half_cheetah.xml, ant.xml; hopper_v4.py ...): sizes, integrator, gears,
// and the total mass worked out from the published geometry and density.
std::vector<ModelFacts> published_facts() {
  // Hopper: torso r 0.05 from z 1.45 to 1.05; thigh r 0.05 to 0.6; leg
  // r 0.04 to 0.1; foot r 0.06 from x -0.13 to 0.26; 1000 kg/m^3.
  const double hopper_mass =
      1000.0 * (capsule_volume(0.05, 0.2) + capsule_volume(0.05, 0.225) + capsule_volume(0.04, 0.25) +
                capsule_volume(0.06, 0.195));
  // Walker2d: the hopper's torso, two thigh + leg pairs, two 0.2 m feet.
  const double walker_mass =
      1000.0 * (capsule_volume(0.05, 0.2) +
                2.0 * (capsule_volume(0.05, 0.225) + capsule_volume(0.04, 0.25) + capsule_volume(0.06, 0.1)));
  // Ant: sphere r 0.25 and twelve capsules r 0.08, eight from (0,0) to
  // (+-0.2, +-0.2) and four to (+-0.4, +-0.4); 5 kg/m^3.
  const double short_half = std::sqrt(0.08) / 2.0;
  const double long_half = std::sqrt(0.32) / 2.0;
  const double ant_mass =
      5.0 * (sphere_volume(0.25) + 8.0 * capsule_volume(0.08, short_half) + 4.0 * capsule_volume(0.08, long_half));
  return {
      {"hopper", 6, 6, 3, 11, 4, 0.002, mjINT_RK4, {200, 200, 200}, hopper_mass},
      {"walker2d", 9, 9, 6, 17, 4, 0.002, mjINT_RK4, {100, 100, 100, 100, 100, 100}, walker_mass},
      // settotalmass="14" scales whatever the capsules weigh.
      {"halfcheetah", 9, 9, 6, 17, 5, 0.01, mjINT_EULER, {120, 90, 60, 120, 60, 30}, 14.0},
      {"ant", 15, 14, 8, 27, 5, 0.01, mjINT_RK4, {150, 150, 150, 150, 150, 150, 150, 150}, ant_mass},
  };
}

TEST(MujocoModelsTest, EveryModelCompilesWithThePublishedSizesGearsTimestepAndMass) {
  for (const ModelFacts& facts : published_facts()) {
    SCOPED_TRACE(facts.task);
    const MujocoEnvironment env(find_locomotion_task(facts.task));
    const mjModel& model = env.model();
    EXPECT_EQ(model.nq, facts.nq);
    EXPECT_EQ(model.nv, facts.nv);
    EXPECT_EQ(model.nu, facts.nu);
    EXPECT_EQ(env.action_size(), facts.nu);
    EXPECT_EQ(env.observation_size(), facts.observation_size);
    EXPECT_EQ(env.task().frame_skip(), facts.frame_skip);
    EXPECT_EQ(model.opt.timestep, facts.timestep);
    EXPECT_EQ(model.opt.integrator, facts.integrator);
    EXPECT_NEAR(env.control_timestep(), facts.frame_skip * facts.timestep, 1e-15);
    for (int i = 0; i < model.nu; ++i) {
      EXPECT_EQ(model.actuator_gear[6 * i], facts.gears[i]) << "actuator " << i;
      EXPECT_TRUE(model.actuator_ctrllimited[i]);
      EXPECT_EQ(model.actuator_ctrlrange[2 * i], -1.0);
      EXPECT_EQ(model.actuator_ctrlrange[2 * i + 1], 1.0);
    }
    EXPECT_NEAR(total_mass(model), facts.total_mass, kMassRelativeTolerance * facts.total_mass);
    EXPECT_EQ(model.opt.gravity[2], -9.81);
  }
}

TEST(MujocoModelsTest, TotalMassesAreTheOnesOfGymnasiumsModels) {
  // The sums above, written out (docs/mujoco.md, "How close our models are").
  const std::vector<std::pair<std::string, double>> masses = {
      {"hopper", 15.820013405927005}, {"walker2d", 23.67713663255508},
      {"halfcheetah", 14.0},          {"ant", 0.9108800827073915}};
  for (const auto& [task, mass] : masses) {
    const MujocoEnvironment env(find_locomotion_task(task));
    EXPECT_NEAR(total_mass(env.model()), mass, kMassRelativeTolerance * mass) << task;
  }
}

TEST(MujocoModelsTest, HopperJointsFeetAndContactsAreThePublishedOnes) {
  const MujocoEnvironment env(find_locomotion_task("hopper"));
  const mjModel& m = env.model();
  // The root: unlimited, no armature or damping; rootz is the height itself.
  for (const char* root : {"rootx", "rootz", "rooty"}) {
    const int j = joint(m, root);
    EXPECT_FALSE(m.jnt_limited[j]) << root;
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 0.0) << root;
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 0.0) << root;
  }
  EXPECT_EQ(m.qpos0[m.jnt_qposadr[joint(m, "rootz")]], 1.25);
  for (const char* hinge : {"thigh_joint", "leg_joint", "foot_joint"}) {
    const int j = joint(m, hinge);
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 1.0) << hinge;
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 1.0) << hinge;
    EXPECT_EQ(m.jnt_axis[3 * j + 1], -1.0) << hinge;
  }
  EXPECT_NEAR(m.jnt_range[2 * joint(m, "thigh_joint")], -150.0 * kDegree, kAngleTolerance);
  EXPECT_NEAR(m.jnt_range[2 * joint(m, "leg_joint")], -150.0 * kDegree, kAngleTolerance);
  EXPECT_NEAR(m.jnt_range[2 * joint(m, "foot_joint") + 1], 45.0 * kDegree, kAngleTolerance);
  // The foot grips twice as hard as the rest; every geom collides with
  // every other and has the 1 mm margin.
  EXPECT_EQ(m.geom_friction[3 * geom(m, "foot_geom")], 2.0);
  EXPECT_EQ(m.geom_friction[3 * geom(m, "thigh_geom")], 0.9);
  EXPECT_EQ(m.geom_friction[3 * geom(m, "floor")], 1.0);
  for (int g = 0; g < m.ngeom; ++g) {
    EXPECT_EQ(m.geom_contype[g], 1);
    EXPECT_EQ(m.geom_conaffinity[g], 1);
    EXPECT_EQ(m.geom_margin[g], 0.001);
  }
  EXPECT_EQ(m.geom_condim[geom(m, "floor")], 3);
  EXPECT_EQ(m.geom_condim[geom(m, "torso_geom")], 1);
  // The foot capsule: radius 0.06, 0.39 m long between its end centres.
  const int foot = geom(m, "foot_geom");
  EXPECT_NEAR(m.geom_size[3 * foot], 0.06, 1e-15);
  EXPECT_NEAR(m.geom_size[3 * foot + 1], 0.195, 1e-15);
}

TEST(MujocoModelsTest, Walker2dKeepsTheUnevenFeetOfItsV4Model) {
  const MujocoEnvironment env(find_locomotion_task("walker2d"));
  const mjModel& m = env.model();
  EXPECT_EQ(m.geom_friction[3 * geom(m, "foot_geom")], 0.9);
  EXPECT_EQ(m.geom_friction[3 * geom(m, "foot_left_geom")], 1.9);
  EXPECT_EQ(m.geom_friction[3 * geom(m, "floor")], 0.7);
  for (const char* hinge : {"thigh_joint", "leg_joint", "foot_joint", "thigh_left_joint", "leg_left_joint",
                            "foot_left_joint"}) {
    const int j = joint(m, hinge);
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 0.01) << hinge;
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 0.1) << hinge;
  }
  // Walker geoms meet the floor only.
  for (int g = 0; g < m.ngeom; ++g) EXPECT_EQ(m.geom_conaffinity[g], g == geom(m, "floor") ? 1 : 0);
}

TEST(MujocoModelsTest, HalfCheetahJointsAreThePublishedSprings) {
  const MujocoEnvironment env(find_locomotion_task("halfcheetah"));
  const mjModel& m = env.model();
  struct Spring {
    const char* name;
    double stiffness, damping, low, high;
  };
  for (const Spring& s : {Spring{"bthigh", 240, 6, -0.52, 1.05}, Spring{"bshin", 180, 4.5, -0.785, 0.785},
                          Spring{"bfoot", 120, 3, -0.4, 0.785}, Spring{"fthigh", 180, 4.5, -1, 0.7},
                          Spring{"fshin", 120, 3, -1.2, 0.87}, Spring{"ffoot", 60, 1.5, -0.5, 0.5}}) {
    const int j = joint(m, s.name);
    EXPECT_EQ(m.jnt_stiffness[j], s.stiffness) << s.name;
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], s.damping) << s.name;
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 0.1) << s.name;
    EXPECT_EQ(m.jnt_range[2 * j], s.low) << s.name;
    EXPECT_EQ(m.jnt_range[2 * j + 1], s.high) << s.name;
  }
  EXPECT_EQ(m.jnt_stiffness[joint(m, "rooty")], 0.0);
  EXPECT_EQ(m.geom_friction[3 * geom(m, "ffoot")], 0.4);
  EXPECT_EQ(m.geom_solimp[mjNIMP * geom(m, "ffoot")], 0.0);
}

TEST(MujocoModelsTest, AntLegsAndActuatorOrderAreThePublishedOnes) {
  const MujocoEnvironment env(find_locomotion_task("ant"));
  const mjModel& m = env.model();
  EXPECT_EQ(m.jnt_type[joint(m, "root")], mjJNT_FREE);
  EXPECT_EQ(m.qpos0[2], 0.75);
  EXPECT_EQ(m.qpos0[3], 1.0);  // upright: the identity quaternion
  // The actuators start with the fourth leg, as in Gymnasium's ant.xml.
  const char* order[] = {"hip_4", "ankle_4", "hip_1", "ankle_1", "hip_2", "ankle_2", "hip_3", "ankle_3"};
  for (int i = 0; i < m.nu; ++i) EXPECT_EQ(m.actuator_trnid[2 * i], joint(m, order[i])) << order[i];
  EXPECT_NEAR(m.jnt_range[2 * joint(m, "hip_1") + 1], 30.0 * kDegree, kAngleTolerance);
  EXPECT_NEAR(m.jnt_range[2 * joint(m, "ankle_1")], 30.0 * kDegree, kAngleTolerance);
  EXPECT_NEAR(m.jnt_range[2 * joint(m, "ankle_2")], -70.0 * kDegree, kAngleTolerance);
  for (int g = 0; g < m.ngeom; ++g) {
    EXPECT_EQ(m.geom_margin[g], 0.01);
    EXPECT_EQ(m.geom_friction[3 * g], 1.0);
    EXPECT_EQ(m.geom_friction[3 * g + 1], 0.5);
  }
  EXPECT_EQ(m.dof_armature[m.jnt_dofadr[joint(m, "hip_3")]], 1.0);
  EXPECT_EQ(m.dof_damping[m.jnt_dofadr[joint(m, "ankle_3")]], 1.0);
}

}  // namespace
}  // namespace uavbench::mujoco
