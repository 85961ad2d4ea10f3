#include "meso/simple_coupling.hpp"

#include "common/check.hpp"

namespace cog::meso {

SimpleCoupling::SimpleCoupling(Eigen::MatrixXd radii, Eigen::VectorXd theta0)
    : radii_(std::move(radii)), theta0_(std::move(theta0)) {
  COG_REQUIRE(radii_.rows() > 0 && radii_.cols() > 0, "simple coupling: radii matrix is empty");
  COG_REQUIRE(theta0_.size() == radii_.cols(),
              "simple coupling: theta0 has " << theta0_.size() << " entries, radii has " << radii_.cols()
                                             << " joint columns");
  COG_REQUIRE(radii_.allFinite() && theta0_.allFinite(), "simple coupling: radii and theta0 must be finite");
  for (int m = 0; m < radii_.rows(); ++m)
    COG_REQUIRE((radii_.row(m).array() != 0.0).any(), "simple coupling: muscle " << m << " spans no joint");
}

void SimpleCoupling::evaluate(const Eigen::VectorXd& theta, Eigen::VectorXd& lengths,
                              Eigen::MatrixXd& moment_arms) const {
  COG_CHECK(theta.size() == radii_.cols(), "simple coupling: wrong joint count");
  lengths.noalias() = radii_ * (theta - theta0_);
  moment_arms = radii_;
}

}  // namespace cog::meso
