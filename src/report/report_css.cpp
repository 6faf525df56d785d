// report_css.cpp: the style sheet of report.html (inline in the page: no network).
#include "report/report_html.h"

namespace hop {

const char* report_css() {
  return R"(
:root { color-scheme: light; }
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #222; background: #f6f6f4;
       margin: 0; line-height: 1.4; }
main { max-width: 1240px; margin: 0 auto; padding: 16px 24px 48px; }
header, section { background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 12px 20px 16px;
                  margin: 16px 0; }
h1 { margin: 4px 0 6px; font-size: 1.6em; }
h2 { margin: 4px 0 4px; font-size: 1.25em; }
p.lead { margin: 4px 0 10px; }
p.how { margin: 0 0 8px; color: #555; font-size: 0.92em; max-width: 70em; }
p.empty { color: #666; font-style: italic; }
dl.facts { display: grid; grid-template-columns: repeat(auto-fill, minmax(190px, 1fr)); gap: 4px 16px; margin: 8px 0; }
dl.facts div { border-bottom: 1px dotted #ccc; padding: 2px 0; overflow-wrap: anywhere; }
dl.facts dt { display: inline; color: #666; font-size: 0.85em; }
dl.facts dt::after { content: ": "; }
dl.facts dd { display: inline; margin: 0; font-variant-numeric: tabular-nums; }
p.key { font-size: 0.9em; color: #444; }
.chip { display: inline-block; width: 0.9em; height: 0.9em; border-radius: 2px; margin: 0 4px 0 6px;
        vertical-align: -0.1em; }
ul.warnings { color: #8a3b00; font-size: 0.9em; }
p.detectable { font-size: 0.9em; }
p.detectable.warn { color: #8a3b00; }
details pre { max-height: 24em; overflow: auto; background: #f4f4f4; padding: 8px; font-size: 0.8em; }
svg.chart { width: 100%; height: auto; display: block; }
.row { display: flex; flex-wrap: wrap; gap: 12px; }
.row > svg { flex: 1 1 460px; min-width: 0; max-width: 700px; }
.wide { overflow-x: auto; }
.wide > svg { min-width: 760px; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(270px, 1fr)); gap: 12px; }
figure { margin: 0; }
figcaption { font-size: 0.85em; color: #444; margin-top: 2px; }
.strobes { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 14px; }
.strobe-pic svg { width: 100%; height: auto; max-height: 360px; display: block; border: 1px solid #eee; }
.table-wrap { overflow-x: auto; }
table.cmp { border-collapse: collapse; font-size: 0.9em; font-variant-numeric: tabular-nums; }
table.cmp th, table.cmp td { border-bottom: 1px solid #e2e2e2; padding: 3px 10px; text-align: right; }
table.cmp th { background: #f0f0f0; position: sticky; top: 0; }
table.cmp td:nth-child(-n+3), table.cmp th:nth-child(-n+3) { text-align: left; }
table.cmp.health td:nth-child(n), table.cmp.health th:nth-child(n) { text-align: right; }
table.cmp.health td:first-child, table.cmp.health th:first-child, table.cmp.health td:last-child,
table.cmp.health th:last-child { text-align: left; }
td.verdict { text-align: left !important; }
td.verdict.better { font-weight: 600; }
td.verdict.same { color: #777; }
footer { color: #777; font-size: 0.85em; text-align: center; }
)";
}

}  // namespace hop
