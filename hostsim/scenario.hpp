// The true trajectory of a simulated unit: what the sensor would measure without noise.
//   static : 10 minutes motionless (plateau 0).
//   stairs : waist-worn; ground floor plus three floors of 1.7 m. A rest on every level, each
//            flight climbed step by step (10 steps of 0.17 m, a smooth rise per step) with a gait
//            bounce at the step frequency; then back down, resting on every level again.
//            Plateau = floor index (0..3) while resting, -1 on the stairs.
//   circle : a rest, then a point on a circle of radius 0.30 m in a vertical plane, 2 minutes
//            each at 0.25, 0.5, 1 and 1.5 Hz (height = R sin(phase), phase continuous, starting
//            at the centre height), then a rest. Plateau 0 at rest, -1 while moving.
//   fall   : standing (plateau 0), a fall of 0.9 m in 0.7 s (constant acceleration from rest,
//            stopped by the floor), lying still (plateau 1).
// height_m is relative to the start. pressure_pa is the ISA pressure height_m above the level
// whose pressure is Environment::base_pressure_pa. The temperature varies slowly (a sinusoid).
// After the scenario's default duration the unit stays where it ended, on its last plateau.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace wimu::hostsim {

struct TruthSample {
  double t_s = 0.0;
  double height_m = 0.0;
  double pressure_pa = 0.0;
  double temperature_c = 0.0;
  int plateau = -1;  // level index while at rest, -1 while moving
};

struct Environment {
  double base_pressure_pa = 101325.0;
  double temperature_c = 24.0;
  double temperature_amplitude_c = 0.5;
  double temperature_period_s = 1800.0;
  double temperature_phase_rad = 0.0;
};

struct StairsParameters {
  int floors = 3;                // above the ground floor
  double floor_height_m = 1.7;
  int steps_per_floor = 10;      // 0.17 m per step
  double step_period_s = 0.55;   // about 1.8 steps per second on stairs
  double bounce_m = 0.03;        // gait bounce amplitude (a bump per step)
  double rest_s = 20.0;          // on every level
  bool come_down = true;
};

struct CircleParameters {
  double radius_m = 0.30;
  std::vector<double> frequencies_hz{0.25, 0.5, 1.0, 1.5};
  double segment_s = 120.0;      // per frequency
  double rest_s = 10.0;          // before and after
};

struct FallParameters {
  double stand_s = 10.0;
  double drop_m = 0.9;
  double fall_s = 0.7;
  double lie_s = 49.3;
};

enum class ScenarioKind { static_rest, stairs, circle, fall };

// "static", "stairs", "circle", "fall".
bool parse_scenario_kind(std::string_view name, ScenarioKind& out);
[[nodiscard]] const char* to_string(ScenarioKind kind);

class Scenario {
 public:
  static Scenario make_static(double duration_s = 600.0, const Environment& env = {});
  static Scenario make_stairs(const StairsParameters& params = {}, const Environment& env = {});
  static Scenario make_circle(const CircleParameters& params = {}, const Environment& env = {});
  static Scenario make_fall(const FallParameters& params = {}, const Environment& env = {});
  static Scenario make(ScenarioKind kind, const Environment& env = {});

  [[nodiscard]] TruthSample at(double t_s) const;
  [[nodiscard]] double default_duration_s() const { return duration_s_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const Environment& environment() const { return env_; }

  // A piece of the trajectory; public so tests can check the plan (plateau heights, times).
  enum class Motion { rest, steps, circle, fall };
  struct Segment {
    Motion motion = Motion::rest;
    double start_s = 0.0;
    double end_s = 0.0;
    double start_height_m = 0.0;
    int plateau = -1;
    // steps: rise per step (negative going down), step period, bounce; circle: radius,
    // frequency, start phase; fall: drop.
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
  };
  [[nodiscard]] const std::vector<Segment>& segments() const { return segments_; }

 private:
  Scenario(std::string name, const Environment& env) : name_(std::move(name)), env_(env) {}
  void add(const Segment& segment);
  [[nodiscard]] double height_in(const Segment& s, double t_s) const;

  std::string name_;
  Environment env_;
  std::vector<Segment> segments_;
  double duration_s_ = 0.0;
};

}  // namespace wimu::hostsim
