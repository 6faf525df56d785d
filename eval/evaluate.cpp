// evaluate.cpp: stances, slip / skid / torque-limit / arm-touch / fall events, model health,
// strides, run row.
#include "evaluate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "chaos.h"
#include "csv.h"
#include "util/hash.h"
#include "util/units.h"

namespace hop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// a peak force beyond this many body weights is a diverged run, not a number to write
constexpr double kMaxPeakForceBw = 1e12;

bool in_contact(const ServoSample& s) { return (s.flags & kFootContact) != 0; }

int segment_of(const ServoSample& s, const Terrain& t, double x) {
  return s.segment >= 0 ? s.segment : segment_index_at(t, x);
}

// why a run's chaos columns are (partly) empty: the first reason that applies, "" when all are computed
const char* chaos_note(const RunRow& run, int strides, const EvalParams& p) {
  if (run.outcome == Outcome::sim_error) return "sim_error";
  if (run.chaotic < 0 && strides < p.lyapunov_min_n) return "too_few_strides";
  if (run.chaotic < 0) return "chaos_undefined";   // enough strides, but the exponent has no estimate
  if (!std::isnan(run.stride_sampen)) return "";
  return strides < p.sampen_min_n ? "short_for_sampen" : "sampen_undefined";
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
  run.chaos_p = c.p_value;
  run.chaos_note = chaos_note(run, static_cast<int>(lengths.size()), p);
  // a backward hop: the next touchdown behind this one (as written in strides.csv)
  run.backward_hops = static_cast<int>(std::count_if(lengths.begin(), lengths.end(), [](double l) { return l < 0; }));
}

/// What one stance contributes to its stride row.
struct StanceInfo {
  bool slipped = false;     ///< a stance slip event in the stance (a touchdown skid is not one)
  bool clipped = false;     ///< the balance torque was clipped in the stance
  double friction = kNaN;   ///< largest friction use |ft| / fn where loaded
  double angle_est = kNaN;  ///< the foot's mean ground-angle estimate over early stance, rad
};

/// A run of consecutive samples with some property (slipping, torque clipped) within a stance.
struct Episode {
  std::size_t start = 0, samples = 0;  ///< first sample; length in samples (a clip: in record periods)
  double slip_m = 0;  ///< distance slid, for a slip episode
  /// for a slip episode: the samples and the distance from the sample at which the leg is loaded on
  /// (all of it for an episode that starts loaded)
  std::size_t loaded_samples = 0;
  double loaded_m = 0;
};

/// One run under evaluation: the record, its terrain and thresholds, and what has been found so far.
/// The stages run in the order of evaluate(); events are collected in that order, then sorted.
class RunEvaluator {
 public:
  RunEvaluator(const RunRecord& rec, const Terrain& terrain, const EvalParams& p)
      : rec_(rec), terrain_(terrain), p_(p), s_(rec.samples), dt_(rec.dt > 0 ? rec.dt : 0.001),
        foot_(foot_name(rec.foot)),
        min_slip_samples_(p.slip_min_s / dt_ - 1e-9),
        angle_window_(static_cast<std::size_t>(std::max(1LL, std::llround(p.ground_angle_window_s / dt_)))),
        skid_window_(static_cast<std::size_t>(std::max(0LL, std::llround(p.skid_window_s / dt_)))),
        load_n_(rec.weight_n > 0 ? p.skid_load_fraction * rec.weight_n : kNaN) {}

  /// Every stage in order; call once.
  RunEvaluation evaluate() {
    fill_run_columns();
    const std::vector<Stance> stances = debounced_stances();
    // a stance that begins with the record had no flight before it: not a touchdown
    const std::size_t first_td = (!stances.empty() && stances.front().touchdown == 0) ? 1 : 0;
    std::vector<StanceInfo> info;
    info.reserve(stances.size());
    for (std::size_t k = 0; k < stances.size(); ++k) info.push_back(scan_stance(stances[k], k >= first_td));
    ev_.run.hops = static_cast<int>(stances.size() - first_td);
    set_stride_metrics(ev_.run, add_strides(stances, first_td, info), p_);
    set_peak_force();
    set_cone_shares();
    add_arm_touches();
    add_end_event();
    std::stable_sort(ev_.events.begin(), ev_.events.end(), event_order);
    return std::move(ev_);
  }

 private:
  // one events.csv row; x may be unknown (NaN: an empty cell) once the state diverged
  void event(double t, double x, int segment, const char* type, double value,
             const std::string& detail = std::string()) {
    if (!std::isfinite(x)) segment = -1;
    ev_.events.push_back({rec_.terrain, foot_, rec_.variant, t, x, segment, type,
                          std::isfinite(value) ? value : 0.0, csv_safe_text(detail), event_value_unit(type)});
  }

  // what the foot's main contact is on (events.csv detail of slip, skid, torque_limit)
  static const char* surface(const ServoSample& a) { return (a.flags & kObstacle) ? "obstacle" : "ground"; }

  // the run's identity and how it ended; the event counts start at zero
  void fill_run_columns() {
    RunRow& run = ev_.run;
    run.terrain = rec_.terrain;
    run.terrain_class = rec_.terrain_class;
    run.difficulty = terrain_.difficulty;
    run.foot = foot_;
    run.variant = rec_.variant;
    run.outcome = rec_.end.outcome;
    run.fall_cause = rec_.end.cause;
    const bool ended_badly = rec_.end.outcome != Outcome::completed;
    run.fall_time_s = ended_badly ? rec_.end.fall_time_s : kNaN;
    run.fall_x_m = ended_badly ? rec_.end.fall_x_m : kNaN;
    run.sim_time_s = std::isfinite(rec_.end.sim_time_s) ? rec_.end.sim_time_s : s_.empty() ? 0.0 : s_.back().t;
    run.distance_m = s_.empty() ? kNaN : static_cast<double>(s_.back().hip_x) - rec_.start_x;
    run.max_friction_use = kNaN;
  }

  // stances of the contact flag, debounced; liftoff also needs the shortest flight
  std::vector<Stance> debounced_stances() const {
    const int debounce = static_cast<int>(std::llround(p_.contact_debounce_s / dt_));
    const int min_flight = static_cast<int>(std::llround(p_.min_flight_s / dt_));
    return find_stances(s_, debounce, std::max(debounce, min_flight));
  }

  // the first sample of a stance at which the leg is loaded: its axial force reaches
  // eval.skid_load_fraction of the weight, at the latest eval.skid_window_s after touchdown
  // (the window alone for a record without the weight)
  std::size_t loaded_sample(const Stance& st) const {
    const std::size_t end = std::min(st.liftoff, st.touchdown + skid_window_);
    if (!(load_n_ >= 0)) return end;
    for (std::size_t i = st.touchdown; i < end; ++i)
      if (s_[i].fh >= load_n_) return i;
    return end;
  }

  // one stance: slip, skid and torque-limit events, end of travel, friction use, ground-angle
  // estimate; a stance that is no touchdown (it begins with the record) has no touchdown skid
  StanceInfo scan_stance(const Stance& st, bool touchdown) {
    StanceInfo in;
    Episode slip, clip;
    const std::size_t loaded = touchdown ? loaded_sample(st) : st.touchdown;
    bool end_of_travel = false;
    double angle_sum = 0;
    int angle_n = 0;
    for (std::size_t i = st.touchdown; i < st.liftoff; ++i) {
      const ServoSample& a = s_[i];
      const bool contact = in_contact(a);
      // slip episode: in contact and faster than the threshold
      const double v = std::fabs(static_cast<double>(a.slip_speed));
      if (contact && v > p_.slip_speed) {
        if (slip.samples++ == 0) slip.start = i;
        slip.slip_m += v * dt_;
        if (i >= loaded) {
          ++slip.loaded_samples;
          slip.loaded_m += v * dt_;
        }
      } else {
        close_slip(slip, in, loaded);
      }
      if (a.flags & kLegEndOfTravel) end_of_travel = true;
      // clipping of the balance torque, in record periods
      if (a.flags & kTbClipped) {
        if (clip.samples == 0) clip.start = i;
        clip.samples += std::max<std::size_t>(1, a.steps);
      }
      // friction use where the foot is loaded
      if (contact && a.fn > p_.friction_fn_floor && std::isfinite(a.ft)) {
        double use = std::fabs(static_cast<double>(a.ft)) / a.fn;
        if (!(in.friction >= use)) in.friction = use;
      }
      // the foot's ground-angle estimate over early stance
      if (contact && i - st.touchdown < angle_window_ && std::isfinite(a.ground_angle_est)) {
        angle_sum += a.ground_angle_est;
        ++angle_n;
      }
    }
    close_slip(slip, in, loaded);
    close_clip(clip, in);
    if (end_of_travel) ++ev_.run.stop_stances;
    if (angle_n > 0) in.angle_est = angle_sum / angle_n;
    if (std::isfinite(in.friction) && !(ev_.run.max_friction_use >= in.friction)) ev_.run.max_friction_use = in.friction;
    return in;
  }

  // A slip episode that lasted long enough is an event: a stance slip when it starts once the leg
  // is loaded (sample `loaded`), else a touchdown skid. A skid that goes on after the leg is loaded
  // becomes a stance slip from that sample, when that part alone lasts long enough: the skid up to
  // the loading, then the slip. The episode starts over.
  void close_slip(Episode& slip, StanceInfo& in, std::size_t loaded) {
    if (slip.samples > 0 && static_cast<double>(slip.samples) >= min_slip_samples_) {
      const bool loaded_part = static_cast<double>(slip.loaded_samples) >= min_slip_samples_;
      if (slip.start >= loaded) {
        add_slip(slip.start, slip.slip_m, in);
      } else if (loaded_part) {
        add_skid(slip.start, slip.slip_m - slip.loaded_m);
        add_slip(loaded, slip.loaded_m, in);
      } else {
        add_skid(slip.start, slip.slip_m);
      }
    }
    slip = Episode{};
  }

  // a touchdown skid from sample `start`, sliding `m` metres
  void add_skid(std::size_t start, double m) {
    const ServoSample& a = s_[start];
    event(a.t, a.foot_x, segment_of(a, terrain_, a.foot_x), "skid", m, surface(a));
    ++ev_.run.skid_events;
  }

  // a stance slip from sample `start`, sliding `m` metres
  void add_slip(std::size_t start, double m, StanceInfo& in) {
    const ServoSample& a = s_[start];
    event(a.t, a.foot_x, segment_of(a, terrain_, a.foot_x), "slip", m, surface(a));
    ++ev_.run.slip_events;
    ev_.run.slip_distance_m += m;
    in.slipped = true;
  }

  // peak ground normal force on the foot over the run, in body weights; NaN without the weight
  // (or for a diverged run whose forces are not numbers any more)
  void set_peak_force() {
    double peak = kNaN;
    for (const ServoSample& a : s_)
      if (std::isfinite(a.fn) && !(peak >= a.fn)) peak = a.fn;
    const double bw = rec_.weight_n > 0 ? peak / rec_.weight_n : kNaN;
    ev_.run.peak_force_bw = std::isfinite(bw) && bw < kMaxPeakForceBw ? bw : kNaN;
  }

  // a stance whose balance torque was clipped for eval.torque_limited_min_s or more in all (the
  // balance servo was held off for about a control period, not a one-step clip at touchdown) is
  // torque-limited: one torque-limit event, valued by the clipped time
  void close_clip(const Episode& clip, StanceInfo& in) {
    if (clip.samples == 0 || static_cast<double>(clip.samples) * dt_ < p_.torque_limited_min_s - 1e-9) return;
    const ServoSample& a = s_[clip.start];
    event(a.t, a.foot_x, segment_of(a, terrain_, a.foot_x), "torque_limit", static_cast<double>(clip.samples) * dt_,
          surface(a));
    ++ev_.run.torque_limited_stances;
    in.clipped = true;
  }

  // the friction cone at the ground, over the loaded time (the foot-contact flag: Fn above the
  // touchdown load): the share in which the foot holds (contact speed at most eval.slip_speed at the
  // start and at the end of the step: the step that ends a slide is at μk through it) and
  // |Ft| > K·Fn, K the anti-slip layer's own in that step — a sliding foot gets μk·Fn whatever the
  // torque, and its slipping is counted as slips and skids; and the share in which no hip torque
  // could have held the cone (kConeInfeasible). NaN without loaded time.
  void set_cone_shares() {
    double loaded = 0, excess = 0, infeasible = 0;
    float before = 0;  // the contact speed at the start of the step: the last sample's
    for (const ServoSample& a : s_) {
      const float start = before;
      before = a.slip_speed;
      if (!in_contact(a)) continue;
      const double w = static_cast<double>(std::max<std::uint16_t>(1, a.steps)) * dt_;
      loaded += w;
      const bool holds = std::fabs(static_cast<double>(a.slip_speed)) <= p_.slip_speed &&
                         std::fabs(static_cast<double>(start)) <= p_.slip_speed;
      if (holds && std::fabs(static_cast<double>(a.ft)) > static_cast<double>(a.k_used) * a.fn) excess += w;
      if (a.flags & kConeInfeasible) infeasible += w;
    }
    RunRow& run = ev_.run;
    run.loaded_s = loaded;
    run.cone_excess_share = loaded > 0 ? excess / loaded : kNaN;
    run.cone_infeasible_share = loaded > 0 ? infeasible / loaded : kNaN;
  }

  // strides: touchdown k to touchdown k + 1; a diverged state (non-finite touchdown) ends the
  // series. Returns the lengths as rounded in strides.csv.
  std::vector<double> add_strides(const std::vector<Stance>& stances, std::size_t first_td,
                                  const std::vector<StanceInfo>& info) {
    std::vector<double> lengths;
    for (std::size_t k = first_td; k + 1 < stances.size(); ++k) {
      const ServoSample& a = s_[stances[k].touchdown];
      const ServoSample& b = s_[stances[k + 1].touchdown];
      if (!std::isfinite(a.foot_x) || !std::isfinite(b.foot_x) || !std::isfinite(a.t) || !std::isfinite(b.t)) break;
      StrideRow r = stride_row(static_cast<int>(k - first_td), stances[k], stances[k + 1], info[k]);
      lengths.push_back(csv_rounded(r.length_m, kStrideLengthPrecision));
      ev_.strides.push_back(r);
    }
    return lengths;
  }

  // one strides.csv row: from this stance's touchdown to the next one's
  StrideRow stride_row(int index, const Stance& st, const Stance& next, const StanceInfo& in) const {
    const ServoSample& a = s_[st.touchdown];
    const ServoSample& b = s_[next.touchdown];
    StrideRow r;
    r.terrain = rec_.terrain;
    r.foot = foot_;
    r.variant = rec_.variant;
    r.stride = index;
    r.t_touchdown_s = a.t;
    r.x_touchdown_m = a.foot_x;
    // an obstacle is an axis-aligned box: its top is level
    const double slope = (a.flags & kObstacle) ? 0.0 : ground_slope_at(terrain_, a.foot_x);
    r.slope_deg = deg_from_rad(slope);
    r.ground_angle_error_deg = deg_from_rad(in.angle_est - slope);  // NaN when no estimate
    r.length_m = static_cast<double>(b.foot_x) - a.foot_x;
    r.period_s = b.t - a.t;
    r.apex_m = apex_between(st.liftoff, next.touchdown);
    r.slipped = in.slipped ? 1 : 0;
    r.torque_limited = in.clipped ? 1 : 0;
    r.friction_use = in.friction;
    return r;
  }

  // apex: highest hip above the ground over samples [from, to); NaN when none is finite
  double apex_between(std::size_t from, std::size_t to) const {
    double apex = kNaN;
    for (std::size_t i = from; i < to; ++i) {
      double h = static_cast<double>(s_[i].hip_y) - ground_height_at(terrain_, s_[i].hip_x);
      if (std::isfinite(h) && !(apex >= h)) apex = h;
    }
    return apex;
  }

  // arm touches: one event per episode of the flag, valued by its duration
  void add_arm_touches() {
    for (std::size_t i = 0; i < s_.size();) {
      if (!(s_[i].flags & kArmTouch)) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < s_.size() && (s_[j].flags & kArmTouch)) ++j;
      event(s_[i].t, s_[i].hip_x, segment_index_at(terrain_, s_[i].hip_x), "arm_touch",
            static_cast<double>(j - i) * dt_);
      ++ev_.run.arm_touches;
      i = j;
    }
  }

  // the end of the run: a fall or sim_error event unless it completed
  void add_end_event() {
    const RunEnd& end = rec_.end;
    if (end.outcome == Outcome::completed) return;
    // a diverged run may have no finite fall time or place: fall back to its end time / last hip x
    double t = std::isfinite(end.fall_time_s) ? end.fall_time_s : end.sim_time_s;
    double x = std::isfinite(end.fall_x_m) ? end.fall_x_m
               : (!s_.empty() && std::isfinite(s_.back().hip_x)) ? s_.back().hip_x : rec_.start_x;
    if (!std::isfinite(t)) t = s_.empty() ? 0.0 : s_.back().t;
    if (end.outcome == Outcome::sim_error)
      event(t, x, segment_index_at(terrain_, x), "sim_error", fall_cause_code(FallCause::sim_error),
            end.message.empty() ? std::string("sim_error") : end.message);
    else
      event(t, x, segment_index_at(terrain_, x), "fall", fall_cause_code(end.cause), to_string(end.cause));
  }

  const RunRecord& rec_;
  const Terrain& terrain_;
  const EvalParams& p_;
  const std::vector<ServoSample>& s_;
  const double dt_;                 ///< sample period, s (0.001 when the record has none)
  const std::string foot_;          ///< the foot letter as a string
  const double min_slip_samples_;   ///< shortest slip episode that is a slip event, samples
  const std::size_t angle_window_;  ///< early-stance samples of the ground-angle estimate
  const std::size_t skid_window_;   ///< samples after touchdown by which the leg counts as loaded
  const double load_n_;             ///< N, leg axial force that loads the leg; NaN without the weight
  RunEvaluation ev_;
};

}  // namespace

int fall_cause_code(FallCause c) { return static_cast<int>(c); }

std::uint64_t chaos_seed(int terrain, const std::string& foot, const std::string& variant) {
  return seed_hash(std::to_string(terrain) + "/" + foot + "/" + variant);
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
    // counted in record periods: a sample of a flight step stands for several
    if (run_len == 0) run_start = i;
    run_len += std::max(1, static_cast<int>(s[i].steps));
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
  return RunEvaluator(rec, terrain, p).evaluate();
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
