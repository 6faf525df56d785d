// hardening_sim_fault_test.cpp: configs and terrain files that make the simulation diverge (absurd
// stiffness, tiny masses, huge thrust, a coarse step) end those runs as outcome sim_error with a
// sim_error event in events.csv; the batch goes on and exits 0 (3 when every run failed), never
// with a crash.
#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include "tests/hardening/signals.h"

using namespace hoptest;

namespace {

struct Fault {
  const char* name;
  std::vector<std::string> args;  ///< extra hopbench run arguments
  const char* terrain;            ///< terrain file contents, or nullptr for generated terrains
  int min_errors;                 ///< at least this many runs must end as sim_error (-1: every run)
};

// a flat profile on absurdly stiff, undamped, bouncy ground
const char* kStiffGround =
    "x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping\n"
    "0.000000,0.000000,20.000000,0.000000,5.000000,5.000000,1.000000,1000000000.0,0.0\n"
    "20.000000,0.000000,20.010000,1.000000,5.000000,5.000000,1.000000,1000000000.0,0.0\n"
    "20.010000,1.000000,40.000000,1.000000,5.000000,5.000000,1.000000,1000000000.0,0.0\n";

std::vector<std::vector<std::string>> csv_rows(const std::string& body) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(body);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) f.push_back(cell), cell.clear();
      else cell += c;
    }
    f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST_CASE("hardening: diverging simulations end as sim_error, the batch goes on", "[hardening]") {
  const std::vector<Fault> faults = {
      // a 1e6 N/m leg spring on a 10 g leg at a 10 ms step: the explicit spring force diverges in
      // every run (exit 3: every run failed)
      {"stiff_leg_coarse_step", {"--set", "sim.dt=0.01", "--set", "hopper.leg_spring=1e6", "--set", "hopper.leg_mass=0.01",
                                 "--set", "hopper.leg_inertia=0.001"},
       nullptr, -1},
      // stiff ankle and toe springs on a light leg at a 10 ms step: feet A and C diverge, foot B
      // (no such spring) runs on: the batch goes on, exit 0
      {"stiff_feet_coarse_step", {"--set", "sim.dt=0.01", "--set", "feet.A.ankle_spring=1e4", "--set",
                                  "feet.C.toe_spring=1e4", "--set", "hopper.leg_inertia=0.001"}, nullptr, 1},
      // an energy cap below the hopper's own energy above the ground: every run is a sim_error
      {"energy_cap", {"--set", "sim.max_energy_ratio=0.5"}, nullptr, -1},
      // absurdly stiff, undamped, bouncy ground with a 1 m step, coarse step; tiny masses; huge
      // thrust on a light body: whatever the outcome, no crash and a consistent report
      {"stiff_ground", {"--set", "sim.dt=0.01"}, kStiffGround, 0},
      {"tiny_masses", {"--set", "hopper.leg_mass=0.01", "--set", "hopper.leg_inertia=0.001", "--set", "feet.A.mass=0.01", "--set", "feet.B.probe_mass=0.01",
                       "--set", "feet.C.mass=0.01", "--set", "hopper.body_inertia=0.01"}, nullptr, 0},
      {"huge_thrust", {"--set", "hopper.max_thrust=1000000", "--set", "controller.hop_height_m=2",
                       "--set", "hopper.body_mass=0.1", "--set", "hopper.body_inertia=0.05"}, nullptr, 0},
  };
  for (const Fault& f : faults) {
    DYNAMIC_SECTION(f.name) {
      TempDir root;
      std::vector<std::string> args = {"run", "--out", root.file("out"), "--terrains", "2", "--duration", "4",
                                       "--threads", "2", "--progress", "never"};
      if (f.terrain) {
        write_text(root.file("stiff.csv"), f.terrain);
        args.insert(args.end(), {"--terrain-file", root.file("stiff.csv")});
      }
      args.insert(args.end(), f.args.begin(), f.args.end());
      int code = wait_for(spawn_logged(hopbench_exe(), args, root.file("log")));
      std::string log = read_text(root.file("log"));
      INFO(f.name << ": exit " << code << "\n" << log);
      REQUIRE((code == 0 || code == 3));

      auto runs = csv_rows(read_text(root.file("out/runs.csv")));
      auto events = csv_rows(read_text(root.file("out/events.csv")));
      REQUIRE(runs.size() > 1);
      REQUIRE(events.size() >= 1);
      int c_outcome = column(runs[0], "outcome"), c_cause = column(runs[0], "fall_cause");
      int e_type = column(events[0], "type"), e_detail = column(events[0], "detail");
      REQUIRE(c_outcome >= 0);
      REQUIRE(e_type >= 0);
      const std::set<std::string> outcomes = {"completed", "fell", "stalled", "sim_error"};
      int errors = 0;
      for (std::size_t i = 1; i < runs.size(); ++i) {
        INFO("run row " << i);
        CHECK(outcomes.count(runs[i][static_cast<std::size_t>(c_outcome)]) == 1);
        if (runs[i][static_cast<std::size_t>(c_outcome)] == "sim_error") {
          ++errors;
          CHECK(runs[i][static_cast<std::size_t>(c_cause)] == "sim_error");
          // its event: same (terrain, foot, variant), type sim_error, with a message
          bool found = false;
          for (std::size_t j = 1; j < events.size(); ++j)
            if (events[j][0] == runs[i][0] && events[j][1] == runs[i][2] && events[j][2] == runs[i][3] &&
                events[j][static_cast<std::size_t>(e_type)] == "sim_error")
              found = found || (e_detail >= 0 && events[j].size() > static_cast<std::size_t>(e_detail) &&
                                !events[j][static_cast<std::size_t>(e_detail)].empty());
          CHECK(found);
        }
      }
      // exit 3 exactly when every run failed
      CHECK(code == (errors == static_cast<int>(runs.size()) - 1 ? 3 : 0));
      const int n_runs = static_cast<int>(runs.size()) - 1;
      if (f.min_errors < 0)
        CHECK(errors == n_runs);
      else
        CHECK(errors >= f.min_errors);
      if (f.min_errors > 0) CHECK(errors < n_runs);  // and the other runs went on
      WARN(f.name << ": " << errors << " of " << runs.size() - 1 << " runs sim_error, exit " << code);
    }
  }
}
