// evaluate.cpp: stances, slip / torque-limit / arm-touch / fall events, strides, run row.
#include "evaluate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "chaos.h"
#include "csv.h"

namespace hop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / 3.14159265358979323846;

bool in_contact(const ServoSample& s) { return (s.flags & kFootContact) != 0; }

int segment_of(const ServoSample& s, const Terrain& t, double x) {
  return s.segment >= 0 ? s.segment : segment_index_at(t, x);
}

// the chaos columns of a run row from a stride-length series
void set_stride_metrics(RunRow& run, const std::vector<double>& lengths, const EvalParams& p) {
  ChaosMetrics c = stride_chaos(lengths, p, chaos_seed(run.terrain, run.foot, run.variant));
  run.stride_mean_m = c.mean;
  run.stride_cv = c.cv;
  run.stride_return_slope = c.return_slope;
  run.stride_period = c.period;
  run.stride_lyapunov = c.lyapunov;
  run.stride_sampen = c.sampen;
  run.chaotic = c.chaotic;
}

}  // namespace

int fall_cause_code(FallCause c) { return static_cast<int>(c); }

std::uint64_t chaos_seed(int terrain, const std::string& foot, const std::string& variant) {
  // FNV-1a over "terrain/foot/variant"
  std::string key = std::to_string(terrain) + "/" + foot + "/" + variant;
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : key) h = (h ^ ch) * 1099511628211ull;
  return h;
}

std::vector<Stance> find_stances(const std::vector<ServoSample>& s, int touchdown_samples, int liftoff_samples) {
  const int need_on = std::max(1, touchdown_samples);
  const int need_off = liftoff_samples < 0 ? need_on : std::max(1, liftoff_samples);
  std::vector<Stance> out;
  bool stance = false;
  std::size_t run_start = 0;
  int run_len = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool raw = in_contact(s[i]);
    if (raw == stance) {
      run_len = 0;
      continue;
    }
    if (run_len++ == 0) run_start = i;
    if (run_len < (raw ? need_on : need_off)) continue;
    // the flag held long enough: the state changes at the start of this run
    if (raw) out.push_back({run_start, s.size()});
    else out.back().liftoff = run_start;
    stance = raw;
    run_len = 0;
  }
  return out;
}

RunEvaluation evaluate_run(const RunRecord& rec, const Terrain& terrain, const EvalParams& p) {
  RunEvaluation ev;
  const std::vector<ServoSample>& s = rec.samples;
  const double dt = rec.dt > 0 ? rec.dt : 0.001;
  const std::string foot(1, rec.foot);
  RunRow& run = ev.run;
  run.terrain = rec.terrain;
  run.terrain_class = rec.terrain_class;
  run.foot = foot;
  run.variant = rec.variant;
  run.outcome = to_string(rec.end.outcome);
  run.fall_cause = to_string(rec.end.cause);
  const bool ended_badly = rec.end.outcome != Outcome::completed;
  run.fall_time_s = ended_badly ? rec.end.fall_time_s : kNaN;
  run.fall_x_m = ended_badly ? rec.end.fall_x_m : kNaN;
  run.sim_time_s = std::isfinite(rec.end.sim_time_s) ? rec.end.sim_time_s : s.empty() ? 0.0 : s.back().t;
  run.distance_m = s.empty() ? kNaN : static_cast<double>(s.back().hip_x) - rec.start_x;
  run.max_friction_use = kNaN;

  // x may be unknown (NaN: an empty cell) once the state diverged
  auto event = [&](double t, double x, int segment, const char* type, double value,
                   const std::string& detail = std::string()) {
    if (!std::isfinite(x)) segment = -1;
    ev.events.push_back({rec.terrain, foot, rec.variant, t, x, segment, type, std::isfinite(value) ? value : 0.0,
                         csv_safe_text(detail)});
  };

  // stances; one that begins with the record had no flight before it: not a touchdown
  const int debounce = static_cast<int>(std::llround(p.contact_debounce_s / dt));
  const int min_flight = static_cast<int>(std::llround(p.min_flight_s / dt));
  std::vector<Stance> stances = find_stances(s, debounce, std::max(debounce, min_flight));
  const std::size_t first_td = (!stances.empty() && stances.front().touchdown == 0) ? 1 : 0;

  // per stance: slips, clipping, friction use, ground-angle estimate
  struct StanceInfo {
    bool slipped = false, clipped = false;
    double friction = kNaN, angle_est = kNaN;
  };
  std::vector<StanceInfo> info(stances.size());
  const double min_slip_samples = p.slip_min_s / dt - 1e-9;
  const std::size_t window_n = static_cast<std::size_t>(std::max(1LL, std::llround(p.ground_angle_window_s / dt)));
  for (std::size_t k = 0; k < stances.size(); ++k) {
    const Stance& st = stances[k];
    StanceInfo& in = info[k];
    double angle_sum = 0;
    int angle_n = 0;
    std::size_t slip_start = 0, slip_n = 0, clip_start = 0, clip_n = 0;
    double slip_dist = 0;
    auto close_slip = [&]() {
      if (slip_n > 0 && static_cast<double>(slip_n) >= min_slip_samples) {
        const ServoSample& a = s[slip_start];
        event(a.t, a.foot_x, segment_of(a, terrain, a.foot_x), "slip", slip_dist);
        ++run.slip_events;
        run.slip_distance_m += slip_dist;
        in.slipped = true;
      }
      slip_n = 0;
      slip_dist = 0;
    };
    for (std::size_t i = st.touchdown; i < st.liftoff; ++i) {
      const ServoSample& a = s[i];
      const bool contact = in_contact(a);
      // slip episode: in contact and faster than the threshold
      const double v = std::fabs(static_cast<double>(a.slip_speed));
      if (contact && v > p.slip_speed) {
        if (slip_n++ == 0) slip_start = i;
        slip_dist += v * dt;
      } else {
        close_slip();
      }
      // clipping of the balance torque
      if (a.flags & kTbClipped) {
        if (clip_n++ == 0) clip_start = i;
      }
      // friction use where the foot is loaded
      if (contact && a.fn > p.friction_fn_floor && std::isfinite(a.ft)) {
        double use = std::fabs(static_cast<double>(a.ft)) / a.fn;
        if (!(in.friction >= use)) in.friction = use;
      }
      // the foot's ground-angle estimate over early stance
      if (contact && i - st.touchdown < window_n && std::isfinite(a.ground_angle_est)) {
        angle_sum += a.ground_angle_est;
        ++angle_n;
      }
    }
    close_slip();
    if (clip_n > 0) {
      const ServoSample& a = s[clip_start];
      event(a.t, a.foot_x, segment_of(a, terrain, a.foot_x), "torque_limit", static_cast<double>(clip_n) * dt);
      ++run.torque_limited_stances;
      in.clipped = true;
    }
    if (angle_n > 0) in.angle_est = angle_sum / angle_n;
    if (std::isfinite(in.friction) && !(run.max_friction_use >= in.friction)) run.max_friction_use = in.friction;
  }
  run.hops = static_cast<int>(stances.size() - first_td);

  // strides: touchdown k to touchdown k + 1; a diverged state (non-finite touchdown) ends the series
  std::vector<double> lengths;
  for (std::size_t k = first_td; k + 1 < stances.size(); ++k) {
    const ServoSample& a = s[stances[k].touchdown];
    const ServoSample& b = s[stances[k + 1].touchdown];
    if (!std::isfinite(a.foot_x) || !std::isfinite(b.foot_x) || !std::isfinite(a.t) || !std::isfinite(b.t)) break;
    StrideRow r;
    r.terrain = rec.terrain;
    r.foot = foot;
    r.variant = rec.variant;
    r.stride = static_cast<int>(k - first_td);
    r.t_touchdown_s = a.t;
    r.x_touchdown_m = a.foot_x;
    // an obstacle is an axis-aligned box: its top is level
    const double slope = (a.flags & kObstacle) ? 0.0 : ground_slope_at(terrain, a.foot_x);
    r.slope_deg = slope * kDeg;
    r.ground_angle_error_deg = (info[k].angle_est - slope) * kDeg;  // NaN when no estimate
    r.length_m = static_cast<double>(b.foot_x) - a.foot_x;
    r.period_s = b.t - a.t;
    // apex: highest hip above the ground between liftoff and the next touchdown
    r.apex_m = kNaN;
    for (std::size_t i = stances[k].liftoff; i < stances[k + 1].touchdown; ++i) {
      double h = static_cast<double>(s[i].hip_y) - ground_height_at(terrain, s[i].hip_x);
      if (std::isfinite(h) && !(r.apex_m >= h)) r.apex_m = h;
    }
    r.slipped = info[k].slipped ? 1 : 0;
    r.torque_limited = info[k].clipped ? 1 : 0;
    r.friction_use = info[k].friction;
    lengths.push_back(csv_rounded(r.length_m, kStrideLengthPrecision));
    ev.strides.push_back(r);
  }
  set_stride_metrics(run, lengths, p);

  // arm touches: episodes of the flag
  for (std::size_t i = 0; i < s.size();) {
    if (!(s[i].flags & kArmTouch)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < s.size() && (s[j].flags & kArmTouch)) ++j;
    event(s[i].t, s[i].hip_x, segment_index_at(terrain, s[i].hip_x), "arm_touch", static_cast<double>(j - i) * dt);
    ++run.arm_touches;
    i = j;
  }

  // the end of the run
  if (ended_badly) {
    // a diverged run may have no finite fall time or place: fall back to its end time / last hip x
    double t = std::isfinite(rec.end.fall_time_s) ? rec.end.fall_time_s : rec.end.sim_time_s;
    double x = std::isfinite(rec.end.fall_x_m) ? rec.end.fall_x_m
               : (!s.empty() && std::isfinite(s.back().hip_x)) ? s.back().hip_x : rec.start_x;
    if (!std::isfinite(t)) t = s.empty() ? 0.0 : s.back().t;
    if (rec.end.outcome == Outcome::sim_error)
      event(t, x, segment_index_at(terrain, x), "sim_error", fall_cause_code(FallCause::sim_error),
            rec.end.message.empty() ? std::string("sim_error") : rec.end.message);
    else
      event(t, x, segment_index_at(terrain, x), "fall", fall_cause_code(rec.end.cause), to_string(rec.end.cause));
  }
  std::stable_sort(ev.events.begin(), ev.events.end(), event_order);
  return ev;
}

void recompute_stride_metrics(RunRow& run, const std::vector<StrideRow>& its_strides, const EvalParams& p) {
  std::vector<StrideRow> st = its_strides;
  std::stable_sort(st.begin(), st.end(), [](const StrideRow& a, const StrideRow& b) { return a.stride < b.stride; });
  std::vector<double> lengths;
  lengths.reserve(st.size());
  for (const StrideRow& r : st) lengths.push_back(csv_rounded(r.length_m, kStrideLengthPrecision));
  set_stride_metrics(run, lengths, p);
}

}  // namespace hop
