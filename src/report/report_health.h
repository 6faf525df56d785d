// report_health.h: the page's section on the friction cone at the ground (model health): how much
// of the loaded stance time the ground force lay outside the anti-slip layer's own cone
// |Ft| <= K·Fn, and how much of it no hip torque could have held it in (docs/report.md).
#pragma once

#include <cstddef>
#include <string>

#include "report/report_html.h"

namespace hop {

/// The section: one row per (foot, variant) over all terrains, from summary.csv, and the runs
/// whose loaded time exceeded the cone most; the first `max_variants` variants (config order) only.
std::string cone_health_html(const ReportData& d, std::size_t max_variants);

}  // namespace hop
