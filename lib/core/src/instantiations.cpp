// The common link counts, compiled once here so that including the headers stays cheap.

#include "gravcomp/compensation.hpp"
#include "gravcomp/kinematics.hpp"
#include "gravcomp/rotating_base.hpp"

namespace gravcomp {

template class Chain<double, 3>;
template class Chain<double, 6>;
template class Chain<double, 7>;
template class Chain<double, Dynamic>;

#define GRAVCOMP_INSTANTIATE(N)                                                                   \
  template Status compensation<double, N>(const Chain<double, N>&, Workspace<double, N>&,        \
                                          const Chain<double, N>::ConstJointRef&,                 \
                                          const Chain<double, N>::Vec3&, Chain<double, N>::JointRef) noexcept; \
  template Status compensationFromPoses<double, N>(                                              \
      const Chain<double, N>&, const detail::PerJoint<Chain<double, N>::Isometry, N>&,            \
      const Chain<double, N>::Vec3&, Chain<double, N>::JointRef) noexcept;                        \
  template Status forwardKinematics<double, N>(const Chain<double, N>&, Workspace<double, N>&,   \
                                               const Chain<double, N>::ConstJointRef&) noexcept;  \
  template Status toolJacobian<double, N>(const Chain<double, N>&, const Workspace<double, N>&,   \
                                          Chain<double, N>::Jacobian&) noexcept;                  \
  template Status exactCompensation<double, N>(const Chain<double, N>&, Workspace<double, N>&,   \
                                               const Chain<double, N>::ConstJointRef&,            \
                                               const BaseSensorReadings<double>&, Chain<double, N>::JointRef) noexcept;
GRAVCOMP_INSTANTIATE(3)
GRAVCOMP_INSTANTIATE(6)
GRAVCOMP_INSTANTIATE(7)
GRAVCOMP_INSTANTIATE(Dynamic)

}  // namespace gravcomp
