#include "gravcomp/control/mode.hpp"

namespace gravcomp::control {
namespace {
struct Named {
  const char* name;
  Mode mode;
};
constexpr Named kModes[] = {{"pd", Mode::PD}, {"pd+sg", Mode::PD_SG}, {"pd+dg", Mode::PD_DG},
                            {"dg", Mode::DG}, {"sg", Mode::SG},       {"pd+exact", Mode::PD_EXACT}};
}  // namespace

bool parseMode(std::string_view name, Mode& mode) noexcept {
  for (const Named& m : kModes)
    if (name == m.name) {
      mode = m.mode;
      return true;
    }
  return false;
}

const char* modeName(Mode mode) noexcept {
  for (const Named& m : kModes)
    if (m.mode == mode) return m.name;
  return "?";
}

}  // namespace gravcomp::control
