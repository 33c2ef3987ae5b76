#include "training_run.hpp"

// TrainingRun (training_run.hpp): its demonstrations (docs/learners.md,
// "Demonstrations") and the reverse curriculum along them.

namespace uavbench::rl {

// Flies `input` in the training environment and records the flight in its
// record; scored on the scene's own too, as the learner's paths are, when
// the run trains in another.
Demonstration TrainingRun::replay_input(DemonstrationInput& input) const {
  const DemonstrationSource source = parse_demonstration_source(input.spec);
  Demonstration demo = replay_demonstration(source, input.path, task_->uav(), task_->scaling(), input.goal);
  input.record.source = input.spec;
  input.record.episode_return = demo.episode_return;
  input.record.landed = demo.landed;
  input.record.collided = demo.collided;
  input.record.steps = demo.steps;
  if (trains_on_another_scene(config_)) {
    const Demonstration on_scene = replay_demonstration(source, input.path, *eval_scene_, task_->scaling(), input.goal);
    input.record.on_scene = DemonstrationRecord::SceneReplay{on_scene.episode_return, on_scene.landed, on_scene.collided};
  }
  return demo;
}

// Replays every demonstration in the training environment; a fresh run
// stores their transitions (with HER) into a buffer sized exactly for them
// and warns once for each that does not land clean, a resumed one loads that
// buffer from its state instead. The curriculum follows the landing
// demonstration with the highest return.
void TrainingRun::replay_demonstrations(bool fresh) {
  if (!has_demonstrations()) return;
  if (config_.demo_dagger_every > 0) {
    if (config_.demo_dagger_teacher.empty()) throw InputError("demo_dagger_every needs a demo_dagger_teacher");
    if (!request_.make_teacher) throw InputError("demo_dagger_every: this program has no teacher to ask");
    teacher_ = request_.make_teacher(config_.demo_dagger_teacher, eval_scene_->scene());
  }
  demonstrations_.clear();
  int capacity = dagger_label_capacity();
  int library_failures = 0;
  const DemonstrationInput* library_input = nullptr;
  for (DemonstrationInput& input : demonstration_inputs_) {
    const DemonstrationSource source = parse_demonstration_source(input.spec);
    Demonstration demo = replay_input(input);
    const bool clean = demo.landed && !demo.collided;
    if (source.from_library()) {
      library_input = &input;
      library_failures += clean ? 0 : 1;
    } else if (fresh && !clean) {
      std::cerr << "train: warning: demonstration " << input.spec
                << (demo.landed ? " lands but collides" : demo.collided ? " collides and does not land" : " does not land")
                << " (return " << demo.episode_return << "); it is used all the same" << std::endl;
    }
    capacity += demo.episode.transitions() * (1 + relabeller_->goals_per_transition());
    demonstrations_.push_back(std::move(demo));
  }
  // A library's entries land clean in the scene they were planned in; the
  // training scene (obstacle_margin, landing_margin) may be stricter.
  if (fresh && library_failures > 0) {
    std::cerr << "train: warning: " << library_failures << " entries of " << library_input->spec
              << " do not land clean in the training scene; they are used all the same, and no episode starts on them"
              << std::endl;
  }
  demonstration_buffer_ = std::make_unique<DemonstrationBuffer>(
      capacity, observation_size(), static_cast<int>(kActionSize), config_.demo_fraction);
  if (fresh) {
    for (const Demonstration& demo : demonstrations_) {
      relabeller_->store(task_->goal_episode(demo.episode), generators_.her, &demonstration_buffer_->transitions());
    }
  }
  // Along one demonstration: the landing one with the highest return. Along
  // a library's: each that lands clean, as the length of the longest.
  curriculum_demonstration_ = -1;
  curriculum_demonstrations_.clear();
  int curriculum_states = 0;
  for (std::size_t i = 0; i < demonstrations_.size(); ++i) {
    const Demonstration& demo = demonstrations_[i];
    const int states = static_cast<int>(demo.episode.states.size());
    // DAgger's labels are only replayed (into the buffer as they come).
    if (parse_demonstration_source(demonstration_inputs_[i].spec).from_teacher()) continue;
    if (demonstration_inputs_[i].goal) {
      if (demo.landed && !demo.collided) {
        curriculum_demonstrations_.push_back(static_cast<int>(i));
        curriculum_states = std::max(curriculum_states, states);
      }
      continue;
    }
    if (!demo.landed || demo.collided) continue;
    if (curriculum_demonstration_ < 0 || demo.episode_return > demonstrations_[curriculum_demonstration_].episode_return) {
      curriculum_demonstration_ = static_cast<int>(i);
      curriculum_states = states;
    }
  }
  if (curriculum_per_query()) curriculum_demonstration_ = -1;
  curriculum_.reset();
  if (curriculum_states > 0 && config_.demo_starts > 0.0) {
    const ReverseCurriculum::Settings settings{config_.demo_starts, config_.demo_start_threshold,
                                               config_.demo_start_window, config_.demo_start_step,
                                               config_.demo_start_exit_rate, config_.demo_starts_after};
    curriculum_ = std::make_unique<ReverseCurriculum>(settings, curriculum_states);
  }
}

// bc_pretrain_updates gradient steps on minibatches drawn from the
// demonstrations alone, every column marked as one (so that behaviour
// cloning sees them all), before a fresh run's first episode. They count as
// updates of the run; the loss log starts with its first episode.
void TrainingRun::pretrain_on_demonstrations() {
  if (!demonstration_buffer_ || config_.bc_pretrain_updates <= 0) return;
  const ReplayBuffer& demonstrations = demonstration_buffer_->transitions();
  if (demonstrations.size() == 0) return;
  const auto start = Clock::now();
  for (int i = 0; i < config_.bc_pretrain_updates; ++i) {
    demonstrations.sample(generators_.replay, &batch_);
    batch_.demonstrations = batch_.size();
    last_losses_ = agent_->update(batch_);
    ++history_.updates;
    if (!last_losses_.finite()) {
      throw std::runtime_error("behaviour-cloning pre-training diverged at update " + std::to_string(i + 1) +
                  " of " + std::to_string(config_.bc_pretrain_updates));
    }
  }
  history_.update_s += seconds_since(start);
}

// The demonstration section of training_state.bin: for each demonstration
// its spec, planner record, path (replayed again on resume, which gives
// the same flight to the bit) and, from a library, its goal; then their
// buffer and the curriculum.
void TrainingRun::save_demonstrations(BinaryWriter& out) const {
  out.write_u64(demonstration_inputs_.size());
  for (const DemonstrationInput& input : demonstration_inputs_) {
    out.write_string(input.spec);
    const DemonstrationRecord& record = input.record;
    out.write_string(record.planner);
    out.write_u64(record.planner_settings.size());
    for (const auto& [key, value] : record.planner_settings) {
      out.write_string(key);
      out.write_string(value);
    }
    out.write_string(record.planner_status);
    out.write_f64(record.planning_time_s);
    out.write_f64(record.time_limit_s);
    out.write_u64(record.planner_seed);
    out.write_u64(input.path.samples.size());
    for (const PathSample& sample : input.path.samples) {
      for (double value : {sample.t, sample.state.x, sample.state.y, sample.state.z, sample.state.psi,
                           sample.state.psi_dot, sample.tau}) {
        out.write_f64(value);
      }
    }
    if (parse_demonstration_source(input.spec).has_own_goal()) {
      out.write_f64(input.goal->x);
      out.write_f64(input.goal->y);
    }
  }
  demonstration_buffer_->transitions().save(out);
  out.write_u32(curriculum_ ? 1u : 0u);
  if (curriculum_) curriculum_->save(out);
  // Which episodes started on the demonstration: unlike an exploring start
  // it cannot be drawn again, since it depends on where the curriculum was.
  out.write_u64(history_.curve.size());
  for (const CurveRow& row : history_.curve) out.write_u32(row.random_start ? 1u : 0u);
}

void TrainingRun::load_demonstrations(BinaryReader& in) {
  const std::uint64_t count = in.read_u64();
  if (count == 0 || count > in.remaining()) in.fail("corrupt training state (demonstrations)");
  demonstration_inputs_.clear();
  for (std::uint64_t i = 0; i < count; ++i) {
    DemonstrationInput input;
    input.spec = in.read_string();
    DemonstrationRecord& record = input.record;
    record.planner = in.read_string();
    const std::uint64_t settings = in.read_u64();
    if (settings > 1000) in.fail("corrupt training state (demonstration planner settings)");
    for (std::uint64_t k = 0; k < settings; ++k) {
      std::string key = in.read_string();
      record.planner_settings[key] = in.read_string();
    }
    record.planner_status = in.read_string();
    record.planning_time_s = in.read_f64();
    record.time_limit_s = in.read_f64();
    record.planner_seed = in.read_u64();
    const std::uint64_t samples = in.read_u64();
    if (samples == 0 || samples > in.remaining() / (7 * sizeof(double))) {
      in.fail("corrupt training state (demonstration path)");
    }
    input.path.samples.resize(samples);
    for (PathSample& sample : input.path.samples) {
      for (double* value : {&sample.t, &sample.state.x, &sample.state.y, &sample.state.z, &sample.state.psi,
                            &sample.state.psi_dot, &sample.tau}) {
        *value = in.read_f64();
      }
    }
    if (parse_demonstration_source(input.spec).has_own_goal()) {
      Goal goal;
      goal.x = in.read_f64();
      goal.y = in.read_f64();
      input.goal = goal;
    }
    demonstration_inputs_.push_back(std::move(input));
  }
  replay_demonstrations(/*fresh=*/false);
  demonstration_buffer_->transitions().load(in, /*into_larger=*/true);
  const bool curriculum = in.read_u32() != 0;
  if (curriculum != (curriculum_ != nullptr)) in.fail("corrupt training state (curriculum)");
  if (curriculum_) curriculum_->load(in);
  if (in.read_u64() != history_.curve.size()) in.fail("corrupt training state (curriculum starts)");
  for (CurveRow& row : history_.curve) row.random_start = in.read_u32() != 0;
  failed_from_start_ = static_cast<int>(std::count_if(history_.curve.begin(), history_.curve.end(), [](const CurveRow& row) {
    return !row.random_start && !(row.success && !row.collided);
  }));
}

// Room in the demonstrations' buffer for every label the run may add: one
// per demo_dagger_every episodes, each at most the scene's episode long.
int TrainingRun::dagger_label_capacity() const {
  if (config_.demo_dagger_every <= 0) return 0;
  const int labels = (identity_.target_episodes + config_.demo_dagger_every - 1) / config_.demo_dagger_every;
  return labels * (task_->uav().scene().max_steps() + 1) * (1 + relabeller_->goals_per_transition());
}

// The label is drawn from the states before the last 20 ahead of the
// episode's first collision, or of its end (where a collision or a miss may
// already be certain), by (seed, episode) alone;
// its answer is flown in the training scene towards the episode's goal, and
// stored with HER only when it lands clean there. Tried labels are kept as
// demonstrations `dagger:TEACHER` (a failed one as its state alone), so
// that run.json counts them and their planning time, and a resumed run
// replays them again.
void TrainingRun::ask_teacher(const EpisodeRecord& episode, const CurveRow& row) {
  if (!teacher_ || row.random_start || (row.success && !row.collided)) return;
  if (++failed_from_start_ % config_.demo_dagger_every != 0) return;
  const auto episode_index = static_cast<std::uint64_t>(history_.episode);
  std::mt19937_64 draw(derive_seed(identity_.seed, RandomStream::kTeacherStates) + episode_index);
  const auto& world = eval_scene_->collision_world();
  const auto hit = std::find_if(episode.states.begin(), episode.states.end(), [&](const UavState& s) { return world.collides(s); });
  const int last = std::max(0, static_cast<int>(hit - episode.states.begin()) - 21);
  const UavState from = episode.states[std::uniform_int_distribution<int>(0, last)(draw)];
  const TeacherLabel label = teacher_(from, episode.goal, derive_seed(identity_.seed, RandomStream::kTeacherPlanner) + episode_index);
  DemonstrationInput input;
  input.spec = "dagger:" + config_.demo_dagger_teacher;
  input.goal = episode.goal;
  input.record.source = input.spec;
  input.record.planner = config_.demo_dagger_teacher;
  input.record.planner_status = label.path.empty() ? "no clean answer" : "clean";
  input.record.planning_time_s = label.planning_time_s;
  if (label.path.empty()) {
    input.path.samples.push_back(PathSample{0.0, from, 0.0});
  } else {
    input.path = label.path;
  }
  Demonstration demo = replay_input(input);
  if (!label.path.empty() && demo.landed && !demo.collided) {
    relabeller_->store(task_->goal_episode(demo.episode), generators_.her, &demonstration_buffer_->transitions());
  }
  demonstration_inputs_.push_back(std::move(input));
  demonstrations_.push_back(std::move(demo));
}

// Whether episode `episode` starts on a demonstration, and where. From a
// library, the entry is drawn by (seed, episode) alone and the start is as
// many states before its end as the curriculum's index is before the end of
// the longest entry (the start of the entry when that is further back).
std::optional<TrainingRun::DemonstrationStart> TrainingRun::demonstration_start(int episode) const {
  if (!curriculum_) return std::nullopt;
  const std::optional<int> index =
      curriculum_->start_for_episode(derive_seed(identity_.seed, RandomStream::kDemonstrationStarts), episode);
  if (!index) return std::nullopt;
  if (!curriculum_per_query()) return DemonstrationStart{curriculum_demonstration_, *index, *index};
  std::mt19937_64 draw(derive_seed(identity_.seed, RandomStream::kDemonstrationEntries) +
                       static_cast<std::uint64_t>(episode));
  std::uniform_int_distribution<std::size_t> entry(0, curriculum_demonstrations_.size() - 1);
  const int demonstration = curriculum_demonstrations_[entry(draw)];
  const int states = static_cast<int>(demonstrations_[static_cast<std::size_t>(demonstration)].episode.states.size());
  const int from_end = curriculum_->states() - 1 - *index;
  return DemonstrationStart{demonstration, std::max(0, states - 1 - from_end), *index};
}

}  // namespace uavbench::rl
