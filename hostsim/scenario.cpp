#include "hostsim/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "hostsim/isa_atmosphere.hpp"

namespace wimu::hostsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

bool parse_scenario_kind(std::string_view name, ScenarioKind& out) {
  if (name == "static") out = ScenarioKind::static_rest;
  else if (name == "stairs") out = ScenarioKind::stairs;
  else if (name == "circle") out = ScenarioKind::circle;
  else if (name == "fall") out = ScenarioKind::fall;
  else return false;
  return true;
}

const char* to_string(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::static_rest: return "static";
    case ScenarioKind::stairs: return "stairs";
    case ScenarioKind::circle: return "circle";
    case ScenarioKind::fall: return "fall";
  }
  return "unknown";
}

void Scenario::add(const Segment& segment) {
  segments_.push_back(segment);
  duration_s_ = segment.end_s;
}

Scenario Scenario::make_static(double duration_s, const Environment& env) {
  Scenario s("static", env);
  Segment rest;
  rest.start_s = 0.0;
  rest.end_s = duration_s;
  rest.plateau = 0;
  s.add(rest);
  return s;
}

Scenario Scenario::make_stairs(const StairsParameters& p, const Environment& env) {
  Scenario s("stairs", env);
  const double rise_m = p.floor_height_m / p.steps_per_floor;
  const double flight_s = p.steps_per_floor * p.step_period_s;
  double t = 0.0;
  auto rest = [&](int level) {
    Segment r;
    r.start_s = t;
    r.end_s = t + p.rest_s;
    r.start_height_m = level * p.floor_height_m;
    r.plateau = level;
    s.add(r);
    t = r.end_s;
  };
  auto flight = [&](int from_level, int direction) {
    Segment f;
    f.motion = Motion::steps;
    f.start_s = t;
    f.end_s = t + flight_s;
    f.start_height_m = from_level * p.floor_height_m;
    f.a = direction * rise_m;
    f.b = p.step_period_s;
    f.c = p.bounce_m;
    s.add(f);
    t = f.end_s;
  };
  rest(0);
  for (int level = 1; level <= p.floors; ++level) {
    flight(level - 1, +1);
    rest(level);
  }
  if (p.come_down) {
    for (int level = p.floors - 1; level >= 0; --level) {
      flight(level + 1, -1);
      rest(level);
    }
  }
  return s;
}

Scenario Scenario::make_circle(const CircleParameters& p, const Environment& env) {
  Scenario s("circle", env);
  double t = 0.0;
  Segment first;
  first.start_s = 0.0;
  first.end_s = p.rest_s;
  first.plateau = 0;
  s.add(first);
  t = first.end_s;
  double phase = 0.0;
  for (const double f_hz : p.frequencies_hz) {
    Segment c;
    c.motion = Motion::circle;
    c.start_s = t;
    c.end_s = t + p.segment_s;
    c.a = p.radius_m;
    c.b = f_hz;
    c.c = phase;
    s.add(c);
    phase = std::fmod(phase + 2.0 * kPi * f_hz * p.segment_s, 2.0 * kPi);
    t = c.end_s;
  }
  Segment last;
  last.start_s = t;
  last.end_s = t + p.rest_s;
  last.start_height_m = p.radius_m * std::sin(phase);
  // Back at rest where it started (whole cycles): the same level as the first rest.
  last.plateau = std::fabs(last.start_height_m) < 1e-9 ? 0 : 1;
  if (std::fabs(last.start_height_m) < 1e-9) last.start_height_m = 0.0;
  s.add(last);
  return s;
}

Scenario Scenario::make_fall(const FallParameters& p, const Environment& env) {
  Scenario s("fall", env);
  Segment stand;
  stand.start_s = 0.0;
  stand.end_s = p.stand_s;
  stand.plateau = 0;
  s.add(stand);
  Segment fall;
  fall.motion = Motion::fall;
  fall.start_s = p.stand_s;
  fall.end_s = p.stand_s + p.fall_s;
  fall.a = p.drop_m;
  s.add(fall);
  Segment lie;
  lie.start_s = fall.end_s;
  lie.end_s = fall.end_s + p.lie_s;
  lie.start_height_m = -p.drop_m;
  lie.plateau = 1;
  s.add(lie);
  return s;
}

Scenario Scenario::make(ScenarioKind kind, const Environment& env) {
  switch (kind) {
    case ScenarioKind::static_rest: return make_static(600.0, env);
    case ScenarioKind::stairs: return make_stairs({}, env);
    case ScenarioKind::circle: return make_circle({}, env);
    case ScenarioKind::fall: return make_fall({}, env);
  }
  return make_static(600.0, env);
}

double Scenario::height_in(const Segment& s, double t_s) const {
  const double dt = std::clamp(t_s - s.start_s, 0.0, s.end_s - s.start_s);
  switch (s.motion) {
    case Motion::rest: return s.start_height_m;
    case Motion::steps: {
      // Step k (0-based) at phase u in [0, 1): the waist rises by a raised cosine over the step
      // and bounces by a bump that is zero at both ends of the step, so every step ends exactly
      // k + 1 rises up.
      const double steps = dt / s.b;
      double k = std::floor(steps);
      double u = steps - k;
      const double total = std::round((s.end_s - s.start_s) / s.b);
      if (k >= total) {
        k = total - 1.0;
        u = 1.0;
      }
      const double rise = 0.5 * (1.0 - std::cos(kPi * u));
      const double bounce = s.c * std::sin(kPi * u);
      return s.start_height_m + s.a * (k + rise) + bounce;
    }
    case Motion::circle:
      return s.start_height_m + s.a * std::sin(s.c + 2.0 * kPi * s.b * dt);
    case Motion::fall: {
      const double u = dt / (s.end_s - s.start_s);
      return s.start_height_m - s.a * u * u;
    }
  }
  return s.start_height_m;
}

TruthSample Scenario::at(double t_s) const {
  TruthSample out;
  out.t_s = t_s;
  // The segment holding t (the last one for any t past the end).
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                             [](double t, const Segment& s) { return t < s.end_s; });
  const Segment& seg = it == segments_.end() ? segments_.back() : *it;
  out.height_m = height_in(seg, t_s);
  out.plateau = seg.motion == Motion::rest ? seg.plateau : -1;
  out.pressure_pa = isa::pressure_above_pa(env_.base_pressure_pa, out.height_m);
  out.temperature_c =
      env_.temperature_c +
      env_.temperature_amplitude_c *
          std::sin(2.0 * kPi * t_s / env_.temperature_period_s + env_.temperature_phase_rad);
  return out;
}

}  // namespace wimu::hostsim
