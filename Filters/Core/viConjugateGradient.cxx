#include "viConjugateGradient.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vi
{
namespace
{

// The constants Hager and Zhang recommend.
constexpr double WolfeDelta = 0.1;
constexpr double WolfeSigma = 0.9;
constexpr double ApproximateWolfeEpsilon = 1e-6;
constexpr double BisectionTheta = 0.5;
constexpr double SecantShrinkGamma = 0.66;
constexpr double BracketGrowth = 5.0;
constexpr double NextStepGrowth = 2.0; // psi2: the previous step times this
constexpr double DescentEta = 0.01;
constexpr int MaximumLineSearchEvaluations = 40;

struct LinePoint
{
  double Alpha = 0.0;
  double Value = 0.0;
  double Slope = 0.0; // d/dalpha f(x + alpha d)
  bool Finite() const { return std::isfinite(this->Value) && std::isfinite(this->Slope); }
};

// phi(alpha) = f(x + alpha d) and its slope, with the gradient kept for the
// caller when the line search ends there.
class LineFunction
{
public:
  LineFunction(const ObjectiveWithGradient& f, const Eigen::VectorXd& x, const Eigen::VectorXd& d, int& evaluations)
    : F(f)
    , X(x)
    , D(d)
    , Evaluations(evaluations)
  {
  }

  LinePoint operator()(double alpha)
  {
    ++this->Evaluations;
    ++this->Calls;
    LinePoint point;
    point.Alpha = alpha;
    Eigen::VectorXd gradient(this->X.size());
    point.Value = this->F(this->X + alpha * this->D, gradient);
    point.Slope = std::isfinite(point.Value) ? gradient.dot(this->D) : -std::numeric_limits<double>::infinity();
    if (point.Finite() && point.Value < this->BestValue)
    {
      this->BestValue = point.Value;
      this->Best = point;
    }
    return point;
  }

  bool Exhausted() const { return this->Calls >= MaximumLineSearchEvaluations; }

  const ObjectiveWithGradient& F;
  const Eigen::VectorXd& X;
  const Eigen::VectorXd& D;
  int& Evaluations;
  int Calls = 0;
  double BestValue = std::numeric_limits<double>::infinity();
  LinePoint Best;
};

class HagerZhangLineSearch
{
public:
  HagerZhangLineSearch(LineFunction& phi, const LinePoint& start)
    : Phi(phi)
    , Start(start)
    , ValueCap(start.Value + ApproximateWolfeEpsilon * std::abs(start.Value))
  {
  }

  // A step that meets the Wolfe or approximate Wolfe conditions, or the best
  // point seen when the evaluation budget runs out first.
  bool Search(double initialStep, LinePoint& result)
  {
    LinePoint a, b;
    if (this->Bracket(initialStep, a, b, result))
    {
      return true;
    }
    while (!this->Phi.Exhausted())
    {
      LinePoint na, nb;
      if (this->SecantSquared(a, b, na, nb, result))
      {
        return true;
      }
      if (nb.Alpha - na.Alpha > SecantShrinkGamma * (b.Alpha - a.Alpha))
      {
        const LinePoint middle = this->Phi(0.5 * (na.Alpha + nb.Alpha));
        if (this->Accept(middle))
        {
          result = middle;
          return true;
        }
        this->Update(na, nb, middle, na, nb);
      }
      a = na;
      b = nb;
      if (!(b.Alpha - a.Alpha > 1e-16 * std::max(1.0, b.Alpha)))
      {
        break;
      }
    }
    return false;
  }

private:
  bool Accept(const LinePoint& c) const
  {
    if (!c.Finite())
    {
      return false;
    }
    const bool curvature = c.Slope >= WolfeSigma * this->Start.Slope;
    const bool wolfe = c.Value - this->Start.Value <= WolfeDelta * c.Alpha * this->Start.Slope;
    const bool approximate =
      (2.0 * WolfeDelta - 1.0) * this->Start.Slope >= c.Slope && c.Value <= this->ValueCap;
    return curvature && (wolfe || approximate) && c.Value <= this->Start.Value;
  }

  bool LowEnough(const LinePoint& c) const { return c.Finite() && c.Value <= this->ValueCap; }

  // Interval [a, b] with phi'(a) < 0, phi(a) low, and phi'(b) >= 0.
  bool Bracket(double step, LinePoint& a, LinePoint& b, LinePoint& accepted)
  {
    a = this->Start;
    while (!this->Phi.Exhausted())
    {
      const LinePoint c = this->Phi(step);
      if (this->Accept(c))
      {
        accepted = c;
        return true;
      }
      if (c.Finite() && c.Slope >= 0.0)
      {
        b = c;
        return false;
      }
      if (!this->LowEnough(c))
      {
        return this->Bisect(this->Start, c, a, b, accepted);
      }
      a = c;
      step *= BracketGrowth;
    }
    b = a;
    return false;
  }

  // Hager and Zhang's U3: shrink [a, b] towards a point where the slope turns.
  bool Bisect(LinePoint a, LinePoint b, LinePoint& na, LinePoint& nb, LinePoint& accepted)
  {
    while (!this->Phi.Exhausted())
    {
      const LinePoint d = this->Phi((1.0 - BisectionTheta) * a.Alpha + BisectionTheta * b.Alpha);
      if (this->Accept(d))
      {
        accepted = d;
        return true;
      }
      if (d.Finite() && d.Slope >= 0.0)
      {
        na = a;
        nb = d;
        return false;
      }
      if (this->LowEnough(d))
      {
        a = d;
      }
      else
      {
        b = d;
      }
    }
    na = a;
    nb = b;
    return false;
  }

  bool Update(const LinePoint& a, const LinePoint& b, const LinePoint& c, LinePoint& na, LinePoint& nb)
  {
    na = a;
    nb = b;
    if (!(c.Alpha > a.Alpha && c.Alpha < b.Alpha))
    {
      return false;
    }
    if (c.Finite() && c.Slope >= 0.0)
    {
      nb = c;
      return false;
    }
    if (this->LowEnough(c))
    {
      na = c;
      return false;
    }
    LinePoint unused;
    return this->Bisect(a, c, na, nb, unused);
  }

  static double Secant(const LinePoint& a, const LinePoint& b)
  {
    const double denominator = b.Slope - a.Slope;
    if (!a.Finite() || !b.Finite() || !(std::abs(denominator) > 0.0))
    {
      return 0.5 * (a.Alpha + b.Alpha);
    }
    const double alpha = (a.Alpha * b.Slope - b.Alpha * a.Slope) / denominator;
    return std::isfinite(alpha) ? alpha : 0.5 * (a.Alpha + b.Alpha);
  }

  bool SecantSquared(const LinePoint& a, const LinePoint& b, LinePoint& na, LinePoint& nb, LinePoint& accepted)
  {
    const LinePoint c = this->Phi(Secant(a, b));
    if (this->Accept(c))
    {
      accepted = c;
      return true;
    }
    LinePoint A, B;
    this->Update(a, b, c, A, B);
    na = A;
    nb = B;
    const bool movedB = c.Alpha == B.Alpha;
    const bool movedA = c.Alpha == A.Alpha;
    if (!(movedA || movedB) || this->Phi.Exhausted())
    {
      return false;
    }
    const LinePoint cc = this->Phi(movedB ? Secant(b, B) : Secant(a, A));
    if (this->Accept(cc))
    {
      accepted = cc;
      return true;
    }
    this->Update(A, B, cc, na, nb);
    return false;
  }

  LineFunction& Phi;
  LinePoint Start;
  double ValueCap;
};

} // namespace

ConjugateGradientResult MinimizeHagerZhang(
  const ObjectiveWithGradient& f, const Eigen::VectorXd& x0, const ConjugateGradientOptions& options)
{
  ConjugateGradientResult result;
  result.X = x0;
  Eigen::VectorXd gradient(x0.size());
  result.Value = f(x0, gradient);
  result.InitialValue = result.Value;
  result.Evaluations = 1;
  if (!std::isfinite(result.Value) || !gradient.allFinite())
  {
    return result;
  }

  Eigen::VectorXd direction = -gradient;
  double previousStep = 0.0;
  for (int iteration = 0; iteration < options.MaximumIterations; ++iteration)
  {
    if (gradient.lpNorm<Eigen::Infinity>() <= options.GradientTolerance * (1.0 + std::abs(result.Value)))
    {
      result.Converged = true;
      break;
    }
    LineFunction phi(f, result.X, direction, result.Evaluations);
    LinePoint start;
    start.Value = result.Value;
    start.Slope = gradient.dot(direction);
    if (!(start.Slope < 0.0))
    {
      direction = -gradient; // restart on a direction that lost descent
      start.Slope = -gradient.squaredNorm();
    }
    const double initialStep =
      previousStep > 0.0 ? NextStepGrowth * previousStep : options.InitialStep / direction.norm();
    HagerZhangLineSearch search(phi, start);
    LinePoint step;
    if (!search.Search(initialStep, step))
    {
      if (!(phi.BestValue < result.Value))
      {
        break; // no lower point along this direction: as good as it gets
      }
      step = phi.Best;
    }
    // The search may have accepted a point other than its last evaluation,
    // so the gradient is recomputed there rather than guessed.
    Eigen::VectorXd newX = result.X + step.Alpha * direction;
    Eigen::VectorXd newGradient(x0.size());
    const double newValue = f(newX, newGradient);
    ++result.Evaluations;
    ++result.Iterations;
    if (!(newValue <= result.Value) || !newGradient.allFinite())
    {
      break;
    }

    const Eigen::VectorXd y = newGradient - gradient;
    const double dy = direction.dot(y);
    double beta = 0.0;
    if (std::abs(dy) > 0.0)
    {
      beta = (y - 2.0 * direction * (y.squaredNorm() / dy)).dot(newGradient) / dy;
      const double lowerBound = -1.0 / (direction.norm() * std::min(DescentEta, gradient.norm()));
      beta = std::max(beta, lowerBound);
    }
    previousStep = step.Alpha * direction.norm() / std::max(1e-300, (-newGradient + beta * direction).norm());
    direction = -newGradient + beta * direction;
    result.X = newX;
    result.Value = newValue;
    gradient = newGradient;
  }
  return result;
}

} // namespace vi
