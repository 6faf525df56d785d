// report_sample_main.cpp: writes the sample batch into DIR and DIR/report.html, with one strobe
// picture of a real simulated run on the sample's first terrain (for the browser test).
//   report_sample DIR           the sample batch and its report
//   report_sample --batch DIR   write_report on an existing batch directory (e.g. of hopbench run)
#include <cmath>
#include <cstdio>
#include <exception>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "config/config.h"
#include "report/report_html.h"
#include "report/strobe_svg.h"
#include "sim/simulation.h"
#include "tests/report/browser/report_sample.h"
#include "util/files.h"

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--batch") {
    try {
      hop::write_report(argv[2]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "report_sample: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: report_sample DIR | report_sample --batch DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    hop::make_dirs(dir);
    hoptest::SampleBatch b;
    b.terrains = 24;
    hoptest::write_sample_batch(dir, b);
    hop::ReportData d = hop::read_report_data(dir);
    // a real run (default config, foot C, 5 s) over the sample's first terrain
    hop::Terrain t = hoptest::sample_terrain(0);
    t.start_x = 2.0;
    hop::Config cfg = hop::default_config();
    cfg.batch.duration_s = 5.0;
    hop::ode_init_process();
    hop::ode_init_thread();
    hop::RunOptions ro;
    ro.trace_period_s = 0.05;
    hop::RunResult rr = hop::simulate_run(t, hop::sim_setup(cfg, hop::Foot::C), ro);
    hop::StrobePicture p;
    p.caption = "T0000 (hills), foot C, variant base: a real 5 s run (sample)";
    p.foot = "C";
    p.svg = hop::strobe_svg(t, rr.trace, 0.05, "sample run");
    d.strobes.push_back(p);
    hop::write_file_atomic(dir + "/report.html", hop::report_html(d));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report_sample: %s\n", e.what());
    return 1;
  }
  return 0;
}
