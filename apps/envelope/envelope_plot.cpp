#include "envelope_plot.hpp"

#include <filesystem>
#include <fstream>

#include "gravcomp/envelope_report.hpp"
#include "python_plot.hpp"

namespace gravcomp::envelope {
namespace {

const char* kPlotScript = R"PY(
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = json.load(open(sys.argv[1]))
groups = [("joints", "joint space")] + ([("motors", "motor space")] if d.get("motors") else [])
fig, axes = plt.subplots(1, len(groups), figsize=(6.5 * len(groups), 4.2), squeeze=False)
for ax, (key, title) in zip(axes[0], groups):
    for o in d[key]:
        xs = [p[0] for p in o["curve"]]; ys = [p[1] for p in o["curve"]]
        ax.plot(xs, ys, marker="o", ms=3, label="%s (%s)" % (o["name"], o["unit"]))
        ax.axhline(o["level_torque"], color=ax.lines[-1].get_color(), lw=0.7, ls=":")
    ax.set_xlabel("tilt limit (deg)"); ax.set_ylabel("worst-case holding torque (N m or N)")
    ax.set_title("%s; dotted: level and still" % title); ax.grid(alpha=0.3); ax.legend(fontsize=8)
fig.suptitle("static holding only (no rotation rates, no arm motion)", fontsize=9)
fig.tight_layout(); fig.savefig(sys.argv[2], dpi=110)
)PY";

}  // namespace

bool plot(const Chain<double, Dynamic>& chain, const Envelope& envelope, const std::string& png) {
  const std::string data = png + ".json.tmp";
  {
    std::ofstream out(data);
    out << envelopeJson(chain, BaseMotionLimits{}, EnvelopeOptions{}, envelope);
    if (!out) return false;
  }
  const bool ok = cli::runPythonScript(kPlotScript, {data, png});
  std::error_code ignored;
  std::filesystem::remove(data, ignored);
  return ok;
}

}  // namespace gravcomp::envelope
