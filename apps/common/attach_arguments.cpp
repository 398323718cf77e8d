#include "attach_arguments.hpp"

#include <algorithm>
#include <cmath>

#include "gravcomp/urdf.hpp"

namespace gravcomp::cli {
namespace {

double time(const char* option, const std::string& text) {
  const double t = parseNumbers(option, text, 1)[0];
  if (!(t >= 0) || t > 1e9) throw UsageError(std::string("--") + option + ": the time must be from 0 to 1e9 s, got '" + printable(text) + "'");
  return t;
}

simbody::Attachment attachment(const std::string& text) {
  const std::vector<std::string> f = commaFields(text);
  if ((f.size() != 3 && f.size() != 6) || f[1].empty())
    throw UsageError("--attach takes T,WHERE,KG[,X,Y,Z] (s, a link's name or tool, kg, m in that link's frame), got '" + printable(text) + "'");
  simbody::Attachment a;
  a.attach_time = time("attach", f[0]);
  a.where = f[1];
  a.mass = parseNumbers("attach", f[2], 1)[0];
  if (!(a.mass > 0) || a.mass > 1000) throw UsageError("--attach: the mass must be above 0 and at most 1000 kg, got '" + printable(f[2]) + "'");
  if (f.size() == 6) {
    for (int k = 0; k < 3; ++k) a.com[k] = parseNumbers("attach", f[3 + static_cast<std::size_t>(k)], 1)[0];
    if (!(a.com.norm() <= 10)) throw UsageError("--attach: the centre of mass must lie within 10 m of the link's origin, got '" + printable(text) + "'");
  }
  return a;
}

}  // namespace

std::vector<simbody::Attachment> parseAttachments(const CommandLine& o) {
  std::vector<simbody::Attachment> out;
  if (o.count("payload")) {
    simbody::Attachment a;
    a.mass = numberOption(o, "payload", 0.0, false);
    if (a.mass > 1000) throw UsageError("--payload must be at most 1000 kg");
    if (a.mass > 0) out.push_back(a);
  }
  for (const std::string& text : o.all("attach")) out.push_back(attachment(text));
  // Detaches in time order, each taking off what is on its link at that time.
  std::vector<std::pair<double, std::string>> detaches;
  for (const std::string& text : o.all("detach")) {
    const std::vector<std::string> f = commaFields(text);
    if (f.size() != 2 || f[1].empty()) throw UsageError("--detach takes T,WHERE (s, a link's name or tool), got '" + printable(text) + "'");
    detaches.emplace_back(time("detach", f[0]), f[1]);
  }
  std::stable_sort(detaches.begin(), detaches.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, where] : detaches) {
    bool any = false;
    for (simbody::Attachment& a : out)
      if (a.where == where && a.attach_time < t && std::isinf(a.detach_time)) {
        a.detach_time = t;
        any = true;
      }
    if (!any) throw UsageError("--detach " + printable(where) + " at " + std::to_string(t) + " s: nothing is attached there before then");
  }
  if (out.size() > static_cast<std::size_t>(simbody::kMaxAttachments))
    throw UsageError("at most " + std::to_string(simbody::kMaxAttachments) + " attachments (--attach and --payload together)");
  return out;
}

}  // namespace gravcomp::cli
