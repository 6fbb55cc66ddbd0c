// Unconstrained minimization by the conjugate gradient method of Hager and
// Zhang (SIAM J. Optim. 16(1), 2005): the direction update that guarantees
// descent, with their approximate-Wolfe line search. Written for the small,
// piecewise smooth problems of the interventions (the cross-section area as
// a function of the plane's tilt, sections 5.1 and 5.2), where a function
// value can also be "undefined" (a trial plane whose section leaves the
// region), reported as +infinity.
#ifndef viConjugateGradient_h
#define viConjugateGradient_h

#include "VirtualInterventionFiltersModule.h"

#include <Eigen/Core>

#include <functional>

namespace vi
{

// Returns f(x) and writes its gradient; +infinity where f is undefined.
using ObjectiveWithGradient = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

struct ConjugateGradientOptions
{
  int MaximumIterations = 100;
  double GradientTolerance = 1e-10; // stop when |gradient|_inf <= this * (1 + |f|)
  double InitialStep = 0.1;         // length of the first trial step along -gradient
};

struct ConjugateGradientResult
{
  Eigen::VectorXd X;
  double Value = 0.0;        // f(X), never larger than f(x0)
  double InitialValue = 0.0; // f(x0)
  int Iterations = 0;
  int Evaluations = 0;
  bool Converged = false; // the gradient test was met (not the iteration cap)
};

// Requires f(x0) finite.
VIRTUALINTERVENTIONFILTERS_EXPORT ConjugateGradientResult MinimizeHagerZhang(
  const ObjectiveWithGradient& f, const Eigen::VectorXd& x0, const ConjugateGradientOptions& options = {});

} // namespace vi

#endif
