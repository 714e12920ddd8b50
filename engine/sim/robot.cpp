#include "engine/sim/robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/sim/drive_force.h"
#include "engine/sim/obstacle_contact.h"
#include "engine/sim/simbody.h"

// Simbody names stay qualified: `using namespace SimTK` next to Eigen does not compile
// (operator hijacking, docs/architecture.md §14). Eigen types only appear at the public interface.

namespace sar::sim {
namespace {

constexpr double kGravity = 9.81;    // m/s^2
constexpr double kWheelBase = 0.23;  // m, Kobuki wheel separation
constexpr double kEps = 1e-9;        // s, time comparisons

/// Simbody's integrator named by sim.integrator (config.h kSimIntegrators).
std::unique_ptr<SimTK::Integrator> make_integrator(const std::string& name,
                                                   const SimTK::System& system) {
  if (name == "rk3") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
  if (name == "rkm") return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  if (name == "rkf") return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  if (name == "rk2") return std::make_unique<SimTK::RungeKutta2Integrator>(system);
  if (name == "euler2") return std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
  throw InputError("sim.integrator: " + not_a_sim_integrator(name));
}

// Action controller. Speeds follow a trapezoid: ramp up at the acceleration, cruise, and
// brake on min(sqrt(2 a e), gain e), which ends on a linear approach with no chatter. The error
// e is measured to where the base would come to rest if the wheels stopped now, so the servo's
// lag does not make it overshoot. 1 m/s^2 is the TurtleBot's velocity smoother limit.
constexpr double kAccel = 1.0;          // m/s^2
constexpr double kAngularAccel = 4.0;   // rad/s^2
constexpr double kDistanceGain = 15.0;  // 1/s, final approach of a forward action
constexpr double kAngleGain = 15.0;     // 1/s, final approach of a turn
constexpr double kHeadingGain = 4.0;    // 1/s, heading drift correction while driving
constexpr double kLineGain = 4.0;       // 1/(m s), lateral offset correction while driving
constexpr double kHoldGain = 2.0;       // 1/s, keeps the centre in place during a turn
// The wheels stop once the predicted resting point is this close to the target: with the
// command ramped to zero over one control period and the servo's lag, the base still coasts
// v (1 / kServoGain + period / 2).
constexpr double kDistanceTolerance = 2e-4;  // m
constexpr double kAngleTolerance = 1e-3;     // rad
// Wheel servo bandwidth (1/s): fast enough that stopped wheels hold the base against a wall's
// rebound, as the Kobuki's motor controllers do.
constexpr double kServoGain = 50.0;
// Stop phase: zero command until the base is at rest (or kMaxSettle has passed).
constexpr double kMinSettle = 0.04;  // s
constexpr double kMaxSettle = 0.5;   // s
constexpr double kRestSpeed = 2e-3;  // m/s
constexpr double kRestRate = 5e-3;   // rad/s
// Beyond these the physics has diverged: the base drives at 0.3 m/s and turns at about 1 rad/s.
constexpr double kMaxSpeed = 10.0;  // m/s
constexpr double kMaxRate = 50.0;   // rad/s

SimTK::MassProperties base_mass(const RobotConfig& rc) {
  // Solid cylinder of radius r and height h, centre of mass at the body origin.
  const double m = rc.mass, r = rc.radius, h = rc.base_height;
  const double side = m * (3.0 * r * r + h * h) / 12.0;
  return SimTK::MassProperties(m, SimTK::Vec3(0.0), SimTK::Inertia(side, side, 0.5 * m * r * r));
}

std::vector<Rect2> footprints(const world::World& world) {
  std::vector<Rect2> rects;
  rects.reserve(world.obstacles.size());
  for (const world::Obstacle& o : world.obstacles)
    rects.push_back(Rect2::make(o.center.x(), o.center.y(), o.size.x(), o.size.y(), o.yaw));
  return rects;
}

// Speed towards a target `error` away: bounded by the cruise rate, the braking curve and the
// linear approach.
double approach_speed(double error, double max_rate, double decel, double gain) {
  const double e = std::abs(error);
  return std::copysign(std::min({max_rate, std::sqrt(2.0 * decel * e), gain * e}), error);
}

// Limits how fast a command may grow (braking is the profile's business).
double ramp(double target, double previous, double step) {
  if (std::abs(target) <= std::abs(previous) || target * previous < 0.0) return target;
  return target > previous ? std::min(target, previous + step) : std::max(target, previous - step);
}

// A Simbody exception's text on one line: whitespace runs collapsed, the "SimTK Exception thrown
// at <file>:<line>:" and "Error detected by Simbody method" preambles dropped, at most 240 chars.
std::string one_line(const char* what) {
  std::string text;
  for (const char* c = what; *c != '\0'; ++c) {
    const bool space = *c == ' ' || *c == '\n' || *c == '\t' || *c == '\r';
    if (space && (text.empty() || text.back() == ' ')) continue;
    text.push_back(space ? ' ' : *c);
  }
  static const std::regex preamble(
      R"(SimTK Exception thrown at [^ ]+:[0-9]+: |Error detected by Simbody method )");
  text = std::regex_replace(text, preamble, "");
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > 240) text = text.substr(0, 237) + "...";
  return text;
}

bool newly_pressed(const Bumps& b, const Bumps& ignored) {
  return (b.left && !ignored.left) || (b.front && !ignored.front) || (b.right && !ignored.right);
}

}  // namespace

struct Robot::Impl {
  Impl(const world::World& w, const Config& c);

  const SimTK::State& state() const { return integrator->getState(); }
  SimTK::Vec3 q() const { return base.getQ(state()); }  // yaw (unwrapped), x, y
  double time() const { return state().getTime(); }
  Bumps bumps() const {
    return bumps_from_contacts(contact->contacts(state()), q()[0], config.sim.bump_force);
  }
  // Base-frame velocity: forward, lateral, yaw rate.
  SimTK::Vec3 body_velocity() const {
    system.realize(state(), SimTK::Stage::Velocity);
    const SimTK::Vec3& v = base.getBodyOriginVelocity(state());
    const double yaw = q()[0], c = std::cos(yaw), s = std::sin(yaw);
    return SimTK::Vec3(c * v[0] + s * v[1], -s * v[0] + c * v[1],
                       base.getBodyAngularVelocity(state())[2]);
  }
  // Ramps the command to (v, omega) over one control period. The command lives outside the
  // State, so the integrator is told that everything from Dynamics on may have changed.
  void ramp_command(double v, double omega) {
    const double now = time();
    command.ramp_to(now, now + config.sim.control_period, v, omega);
    integrator->reinitialize(SimTK::Stage::Dynamics, false);
  }
  // Holds (v, omega) from now on: a step in the wheel forces (a bumper stop, teleoperation).
  void hold_command(double v, double omega) {
    command.hold(v, omega);
    integrator->reinitialize(SimTK::Stage::Dynamics, false);
  }
  // Throws PhysicsDiverged unless the state is one a TurtleBot can be in.
  void check_plausible() const {
    const SimTK::State& s = state();
    const SimTK::Vec3 q = base.getQ(s), u = base.getU(s);
    char why[160] = "";
    if (!q.isFinite() || !u.isFinite() || !std::isfinite(s.getTime()))
      std::snprintf(why, sizeof why, "the state is not finite");
    else if (std::hypot(u[1], u[2]) > kMaxSpeed || std::abs(u[0]) > kMaxRate)
      std::snprintf(why, sizeof why, "the base moves at %.3g m/s, %.3g rad/s",
                    std::hypot(u[1], u[2]), u[0]);
    else if (q[1] < bounds[0] || q[1] > bounds[2] || q[2] < bounds[1] || q[2] > bounds[3])
      std::snprintf(why, sizeof why, "the base centre (%.3f, %.3f) left the world", q[1], q[2]);
    else
      for (const Rect2& r : obstacles)
        if (disc_rect_penetration(r, q[1], q[2], 0.0).hit) {
          std::snprintf(why, sizeof why, "the base centre (%.3f, %.3f) is inside an obstacle", q[1],
                        q[2]);
          break;
        }
    if (why[0] != '\0') diverged(why);
  }
  [[noreturn]] void diverged(const std::string& why) const {
    char at[48];
    std::snprintf(at, sizeof at, "physics diverged at t = %.3f s: ", time());
    throw PhysicsDiverged(at + why);
  }
  // One internal integrator step towards t (stepTo may also return without advancing).
  void step_towards(double t) {
    try {
      integrator->stepTo(t);
    } catch (const std::exception& e) {  // SimTK::Integrator::StepFailed and kin
      diverged("Simbody: " + one_line(e.what()));
    }
    const SimTK::Vec3 now = q();
    path += std::hypot(now[1] - last_x, now[2] - last_y);
    last_x = now[1];
    last_y = now[2];
  }

  Config config;
  DriveCommand command;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::MobilizedBody::Planar base;
  const ObstacleContact* contact = nullptr;
  SimTK::State initial;
  std::unique_ptr<SimTK::Integrator> integrator;
  double first_step = 0.0;       // s, the integrator's first step after initialize() without a hint
  std::vector<Rect2> obstacles;  // footprints, for the tunnelling check
  double bounds[4] = {0, 0, 0, 0};                // the world's box: min x, min y, max x, max y
  double path = 0.0, last_x = 0.0, last_y = 0.0;  // path length of the base centre
};

Robot::Impl::Impl(const world::World& w, const Config& c)
    : config(c),
      matter(system),
      forces(system),
      base(matter.updGround(), SimTK::Body::Rigid(base_mass(c.robot))) {
  const double traction = c.sim.traction * c.robot.mass * kGravity;
  DriveParams drive;
  drive.mass = c.robot.mass;
  drive.yaw_inertia = 0.5 * c.robot.mass * c.robot.radius * c.robot.radius;
  drive.max_wheel_force = 0.5 * traction;
  drive.wheel_base = kWheelBase;
  drive.speed_gain = drive.turn_gain = kServoGain;
  SimTK::Force::Custom(forces, new DriveForce(base, command, drive));

  ContactParams cp;
  cp.radius = c.robot.radius;
  cp.stiffness = c.sim.contact_stiffness;
  cp.dissipation = c.sim.contact_dissipation;
  cp.friction = c.sim.contact_friction;
  obstacles = footprints(w);
  if (!w.bounds.isEmpty()) {  // a world built in code may leave them unset: no bounds check then
    bounds[0] = w.bounds.min().x();
    bounds[1] = w.bounds.min().y();
    bounds[2] = w.bounds.max().x();
    bounds[3] = w.bounds.max().y();
  } else {
    bounds[0] = bounds[1] = -std::numeric_limits<double>::infinity();
    bounds[2] = bounds[3] = std::numeric_limits<double>::infinity();
  }
  auto* obstacle_contact = new ObstacleContact(forces, base, obstacles, cp);
  contact = obstacle_contact;
  SimTK::Force::Custom(forces, obstacle_contact);  // the subsystem owns it

  initial = system.realizeTopology();
  system.realizeModel(initial);
  integrator = make_integrator(c.sim.integrator, system);
  integrator->setAccuracy(c.sim.accuracy);
  integrator->setMaximumStepSize(c.sim.max_step);
  integrator->setAllowInterpolation(false);      // every returned state is a real step end
  integrator->setReturnEveryInternalStep(true);  // bumpers are checked after every step
  // What initialize() starts with when given no initial step: restore() sets another, so every
  // reset() sets this one back.
  integrator->initialize(initial);
  first_step = integrator->getPredictedNextStepSize();
}

Robot::Robot(const world::World& world, const Config& config)
    : impl_(std::make_unique<Impl>(world, config)) {
  reset(world.start);
}

Robot::~Robot() = default;

void Robot::reset(const Pose2& pose) {
  RobotState rest;  // at rest, time 0, no command
  rest.q = {pose.yaw, pose.x, pose.y};
  rest.step_size = impl_->first_step;
  restore(rest);
}

RobotState Robot::state() const {
  const Impl& m = *impl_;
  const SimTK::State& s = m.state();
  const SimTK::Vec3 q = m.base.getQ(s), u = m.base.getU(s);
  RobotState r;
  r.q = {q[0], q[1], q[2]};
  r.u = {u[0], u[1], u[2]};
  r.time = s.getTime();
  r.command = m.command;
  r.step_size = m.integrator->getPredictedNextStepSize();
  return r;
}

void Robot::restore(const RobotState& r) {
  const DriveCommand& c = r.command;
  for (double v : {r.q[0], r.q[1], r.q[2], r.u[0], r.u[1], r.u[2], r.time, c.t0, c.t1, c.v0, c.v1,
                   c.omega0, c.omega1, r.step_size})
    if (!std::isfinite(v)) throw InputError("robot state: a non-finite number");
  if (!(r.step_size > 0.0))
    throw InputError("robot state: the integrator step size must be positive");
  if (r.time < 0.0) throw InputError("robot state: negative time");
  Impl& m = *impl_;
  SimTK::State s = m.initial;
  s.setTime(r.time);
  m.base.setQ(s, SimTK::Vec3(r.q[0], r.q[1], r.q[2]));
  m.base.setU(s, SimTK::Vec3(r.u[0], r.u[1], r.u[2]));
  m.command = r.command;
  m.integrator->setInitialStepSize(r.step_size);
  m.integrator->initialize(s);
  m.path = 0.0;
  m.last_x = r.q[1];
  m.last_y = r.q[2];
}

Pose2 Robot::pose() const {
  const SimTK::Vec3 q = impl_->q();
  return Pose2{q[1], q[2], wrap_angle(q[0])};
}

double Robot::time() const { return impl_->time(); }

Eigen::Vector3d Robot::velocity() const {
  const SimTK::Vec3 v = impl_->body_velocity();
  return {v[0], v[1], v[2]};
}

Bumps Robot::bumps() const { return impl_->bumps(); }

Eigen::Vector2d Robot::contact_force() const {
  const SimTK::Vec2 f = total_contact_force(impl_->contact->contacts(impl_->state()));
  return {f[0], f[1]};
}

void Robot::drive(double v, double omega, double dt) {
  Impl& m = *impl_;
  m.hold_command(v, omega);
  const double t_end = m.time() + dt;
  while (m.time() < t_end - kEps) m.step_towards(t_end);
  m.check_plausible();
}

ActionResult Robot::execute(Action action, const SensorCallback& on_sensor) {
  Impl& m = *impl_;
  const SimConfig& sc = m.config.sim;
  const ActionTarget target = action_target(action, sc.forward_distance);
  const bool forward = action == Action::Forward;
  const SimTK::Vec3 q0 = m.q();
  const double t0 = m.time();
  const double hx = std::cos(q0[0]), hy = std::sin(q0[0]);
  const double speed = m.config.robot.forward_speed, rate = m.config.robot.turn_rate;
  const double nominal = forward ? target.distance / speed : std::abs(target.angle) / rate;
  const double deadline = t0 + sc.timeout_factor * nominal + 1.0;

  ActionResult result;
  result.action = action;
  // An action may start in contact. A turn is stopped only by arcs that get pressed during it;
  // forward by the front arc or a newly pressed side arc (a side already touching a wall lets
  // the base slide along it, as a Kobuki does). `bumped` reports arcs newly pressed during the
  // action and arcs still pressed at its end: a turn away from a wall is no collision.
  const Bumps at_start = m.bumps();
  const Bumps ignored = forward ? Bumps{at_start.left, false, at_start.right} : at_start;
  m.path = 0.0;
  double next_sensor = t0 + sc.sensor_period;
  const double coast = 1.0 / kServoGain + 0.5 * sc.control_period;
  bool settling = false;
  double settle_start = 0.0, v_cmd = 0.0, w_cmd = 0.0;

  for (long tick = 0;; ++tick) {
    const double t = m.time();
    const SimTK::Vec3 q = m.q();
    const double dx = q[1] - q0[1], dy = q[2] - q0[2];
    const SimTK::Vec3 vel = m.body_velocity();
    if (!settling) {
      if (forward) {
        // Where the base would come to rest if the wheels stopped now, short of the target.
        const double error = target.distance - (dx * hx + dy * hy) - vel[0] * coast;
        const double lateral = -dx * hy + dy * hx;
        settling = std::abs(error) < kDistanceTolerance;
        v_cmd = ramp(approach_speed(error, speed, kAccel, kDistanceGain), v_cmd,
                     kAccel * sc.control_period);
        w_cmd = -kHeadingGain * (q[0] - q0[0]) - kLineGain * lateral * v_cmd / speed;
      } else {
        const double error = target.angle - (q[0] - q0[0]) - vel[2] * coast;
        settling = std::abs(error) < kAngleTolerance;
        w_cmd = ramp(approach_speed(error, rate, kAngularAccel, kAngleGain), w_cmd,
                     kAngularAccel * sc.control_period);
        v_cmd = -kHoldGain * (dx * std::cos(q[0]) + dy * std::sin(q[0]));
      }
      if (!settling && t >= deadline - kEps) settling = result.timed_out = true;
      if (settling) settle_start = t;
    }
    if (settling) {
      v_cmd = w_cmd = 0.0;
      const bool at_rest = std::abs(vel[0]) < kRestSpeed && std::abs(vel[1]) < kRestSpeed &&
                           std::abs(vel[2]) < kRestRate;
      if ((at_rest && t - settle_start >= kMinSettle - kEps) ||
          t - settle_start >= kMaxSettle - kEps)
        break;
    }
    if (t >= next_sensor - kEps) {
      if (on_sensor) on_sensor(Pose2{q[1], q[2], wrap_angle(q[0])}, t);
      next_sensor += sc.sensor_period;
    }
    m.ramp_command(v_cmd, w_cmd);

    // One control period, internal step by internal step: a pressed bumper stops the wheels
    // at once, and a Kinect frame due inside the period is taken at its exact time.
    const double t_next = t0 + static_cast<double>(tick + 1) * sc.control_period;
    while (m.time() < t_next - kEps) {
      m.step_towards(std::min(t_next, next_sensor));
      const Bumps b = m.bumps();
      result.bumped |=
          Bumps{b.left && !ignored.left, b.front && !ignored.front, b.right && !ignored.right};
      if (!settling && newly_pressed(b, ignored)) {
        settling = true;
        settle_start = m.time();
        m.hold_command(0.0, 0.0);
      }
      const double now = m.time();
      if (now >= next_sensor - kEps && now < t_next - kEps) {
        if (on_sensor) on_sensor(pose(), now);
        next_sensor += sc.sensor_period;
      }
    }
    m.check_plausible();
  }

  result.bumped |= m.bumps();
  result.distance = m.path;
  result.turned = m.q()[0] - q0[0];
  result.sim_time = m.time() - t0;
  result.end_pose = pose();
  if (on_sensor) on_sensor(result.end_pose, m.time());
  return result;
}

}  // namespace sar::sim
