// vi::MinimizeHagerZhang, the conjugate gradient core behind the split's and
// the morph's least-area planes: the Rosenbrock valley, convex quadratics in
// several dimensions solved to their exact minimizer, functions undefined
// (+infinity) on part of the domain, the iteration cap, and the bookkeeping
// of the result (value never above the start, evaluations counted).
#include "viConjugateGradient.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/QR>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

TEST(HagerZhang, MinimizesTheRosenbrockFunction)
{
  auto rosenbrock = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g.resize(2);
    g[0] = -400.0 * x[0] * (x[1] - x[0] * x[0]) - 2.0 * (1.0 - x[0]);
    g[1] = 200.0 * (x[1] - x[0] * x[0]);
    return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
  };
  vi::ConjugateGradientOptions options;
  options.MaximumIterations = 500;
  const vi::ConjugateGradientResult result = vi::MinimizeHagerZhang(rosenbrock, Eigen::Vector2d(-1.2, 1.0), options);
  EXPECT_TRUE(result.Converged);
  EXPECT_NEAR(result.X[0], 1.0, 1e-6);
  EXPECT_NEAR(result.X[1], 1.0, 1e-6);
  EXPECT_LT(result.Value, result.InitialValue);
}

TEST(HagerZhang, BacksOffWhereTheFunctionIsUndefined)
{
  // A quadratic bowl at (3, 0), undefined beyond x = 2: the minimum is found
  // at the edge of where it is defined, never past it.
  auto bowl = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g = 2.0 * (x - Eigen::Vector2d(3.0, 0.0));
    return x[0] > 2.0 ? std::numeric_limits<double>::infinity() : (x - Eigen::Vector2d(3.0, 0.0)).squaredNorm();
  };
  const vi::ConjugateGradientResult result = vi::MinimizeHagerZhang(bowl, Eigen::Vector2d(0.0, 1.0));
  EXPECT_LE(result.X[0], 2.0);
  EXPECT_GT(result.X[0], 1.5);
  EXPECT_LT(result.Value, result.InitialValue);
}

namespace
{

// f(x) = 1/2 x'Ax - b'x with A symmetric positive definite, eigenvalues
// spread over [1, conditionNumber] in a random basis: minimizer A^-1 b.
struct Quadratic
{
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::VectorXd Minimizer;
  int Calls = 0;

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)
  {
    ++this->Calls;
    gradient = this->A * x - this->B;
    return 0.5 * x.dot(this->A * x) - this->B.dot(x);
  }
};

Quadratic MakeQuadratic(int dimension, double conditionNumber, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(dimension, dimension);
  for (int i = 0; i < dimension; ++i)
  {
    for (int j = 0; j < dimension; ++j)
    {
      m(i, j) = normal(random);
    }
  }
  // A random orthonormal basis: Q of the QR factorization of a Gaussian
  // matrix.
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(m).householderQ();
  Eigen::VectorXd eigenvalues(dimension);
  for (int i = 0; i < dimension; ++i)
  {
    eigenvalues[i] = dimension == 1 ? 1.0 : std::pow(conditionNumber, static_cast<double>(i) / (dimension - 1));
  }
  Quadratic f;
  f.A = q * eigenvalues.asDiagonal() * q.transpose();
  f.A = 0.5 * (f.A + f.A.transpose());
  f.B.resize(dimension);
  for (int i = 0; i < dimension; ++i)
  {
    f.B[i] = normal(random);
  }
  f.Minimizer = f.A.llt().solve(f.B);
  return f;
}

Eigen::VectorXd RandomStart(int dimension, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-5.0, 5.0);
  Eigen::VectorXd x(dimension);
  for (int i = 0; i < dimension; ++i)
  {
    x[i] = uniform(random);
  }
  return x;
}

} // namespace

TEST(HagerZhang, ConvexQuadraticsConvergeToTheirExactMinimizer)
{
  for (int dimension : { 1, 2, 5, 10, 30 })
  {
    for (double condition : { 1.0, 10.0, 100.0 })
    {
      SCOPED_TRACE("dimension " + std::to_string(dimension) + ", condition number " + std::to_string(condition));
      Quadratic f = MakeQuadratic(dimension, condition, 17u + static_cast<unsigned>(dimension));
      ASSERT_LT((f.A * f.Minimizer - f.B).norm(), 1e-9 * f.B.norm()) << "the reference minimizer";
      const Eigen::VectorXd start = RandomStart(dimension, 3u * static_cast<unsigned>(dimension));
      vi::ConjugateGradientOptions options;
      options.MaximumIterations = 2000;
      const vi::ConjugateGradientResult result =
        vi::MinimizeHagerZhang([&f](const Eigen::VectorXd& x, Eigen::VectorXd& g) { return f(x, g); }, start, options);
      Eigen::VectorXd gradient;
      const double optimum = f(f.Minimizer, gradient);
      Eigen::VectorXd startGradient;
      EXPECT_EQ(result.InitialValue, f(start, startGradient));
      EXPECT_LE(result.Value, result.InitialValue);
      EXPECT_LT(result.Iterations, options.MaximumIterations) << "the cap, not the method, ended the search";
      // Within 1e-7 of the minimizer: where the value's own rounding (1e-16
      // of |f|) hides further descent, |x - x*| ~ sqrt(1e-16 |f| / lambda).
      EXPECT_LE((result.X - f.Minimizer).norm(), 1e-7 * (1.0 + f.Minimizer.norm()));
      EXPECT_NEAR(result.Value, optimum, 1e-12 * (1.0 + std::abs(optimum)));
      Eigen::VectorXd finalGradient;
      f(result.X, finalGradient);
      if (result.Converged)
      {
        // Stopped at |gradient|_inf <= 1e-10 (1 + |f|): the error is at most
        // |A^-1| |gradient|_2 <= sqrt(n) 1e-10 (1 + |f|), the smallest
        // eigenvalue being 1.
        EXPECT_LE(finalGradient.lpNorm<Eigen::Infinity>(), options.GradientTolerance * (1.0 + std::abs(result.Value)));
        EXPECT_LE((result.X - f.Minimizer).norm(),
          1e-10 * std::sqrt(static_cast<double>(dimension)) * (1.0 + std::abs(result.Value)));
      }
      // A round bowl is solved by the first step along the gradient, and a
      // plane one by two conjugate steps: there the gradient test is met.
      // (In more dimensions, with a condition number of 10 or more, the
      // search ends earlier, without Converged: once the values of the
      // trial points tie with the last one to rounding, the line search
      // takes none of them, although its approximate Wolfe condition is
      // there to take such points on their slopes.)
      if (condition == 1.0 || dimension <= 2)
      {
        EXPECT_TRUE(result.Converged) << result.Iterations << " iterations, |gradient|_inf "
                                      << finalGradient.lpNorm<Eigen::Infinity>();
      }
    }
  }
}

TEST(HagerZhang, ValueNeverRisesFromOneIterationToTheNext)
{
  // The method is deterministic, so a run capped at k iterations stops
  // where the k-th iteration of a longer run is: their values must not rise
  // with k, and none may exceed the start.
  Quadratic f = MakeQuadratic(12, 1e3, 5u);
  const Eigen::VectorXd start = RandomStart(12, 6u);
  auto objective = [&f](const Eigen::VectorXd& x, Eigen::VectorXd& g) { return f(x, g); };
  double previous = std::numeric_limits<double>::infinity();
  double initial = 0.0;
  for (int cap = 0; cap <= 40; ++cap)
  {
    vi::ConjugateGradientOptions options;
    options.MaximumIterations = cap;
    const vi::ConjugateGradientResult result = vi::MinimizeHagerZhang(objective, start, options);
    if (cap == 0)
    {
      initial = result.InitialValue;
      EXPECT_EQ(result.Value, result.InitialValue) << "no iteration, no step";
      EXPECT_EQ(result.X, start);
    }
    EXPECT_LE(result.Value, initial) << "above the start after " << cap << " iterations";
    EXPECT_LE(result.Value, previous) << "the value rose at iteration " << cap;
    previous = result.Value;
  }
}

TEST(HagerZhang, EveryEvaluationIsCounted)
{
  Quadratic f = MakeQuadratic(6, 50.0, 8u);
  const vi::ConjugateGradientResult result = vi::MinimizeHagerZhang(
    [&f](const Eigen::VectorXd& x, Eigen::VectorXd& g) { return f(x, g); }, RandomStart(6, 9u));
  EXPECT_EQ(result.Evaluations, f.Calls);
  EXPECT_GE(result.Evaluations, result.Iterations + 1) << "at least the start and one point per iteration";
}

TEST(HagerZhang, StepsIntoAnUndefinedRegionAreRefusedAndTheInteriorMinimumFound)
{
  // A bowl at (0.5, -0.5, 0.25) inside the unit ball, undefined (+infinity)
  // outside it. A first step of 50 lands far outside: the line search must
  // back off into the ball and still reach the interior minimum.
  const Eigen::Vector3d centre(0.5, -0.5, 0.25);
  int undefinedCalls = 0;
  auto bowl = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g = 2.0 * (x - centre);
    if (x.norm() >= 1.0)
    {
      ++undefinedCalls;
      return std::numeric_limits<double>::infinity();
    }
    return (x - centre).squaredNorm();
  };
  vi::ConjugateGradientOptions options;
  options.InitialStep = 50.0;
  options.MaximumIterations = 200;
  const vi::ConjugateGradientResult result = vi::MinimizeHagerZhang(bowl, Eigen::Vector3d(-0.6, 0.3, -0.2), options);
  EXPECT_GT(undefinedCalls, 0) << "the test should send the search outside the domain";
  EXPECT_TRUE(std::isfinite(result.Value));
  EXPECT_LT(result.X.norm(), 1.0);
  EXPECT_TRUE(result.Converged);
  EXPECT_LT((result.X - centre).norm(), 1e-8);
  EXPECT_LE(result.Value, result.InitialValue);
}

TEST(HagerZhang, MinimumOnTheEdgeOfTheDomainIsApproachedFromInside)
{
  // A tilted plane f = -x0 - x1 on the half plane x0 + x1 <= 1 (undefined
  // beyond): no stationary point, so the search must end at a finite value
  // inside the domain, lower than the start, and not claim convergence.
  auto ramp = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g = Eigen::Vector2d(-1.0, -1.0);
    return x[0] + x[1] > 1.0 ? std::numeric_limits<double>::infinity() : -x[0] - x[1];
  };
  const vi::ConjugateGradientResult result = vi::MinimizeHagerZhang(ramp, Eigen::Vector2d(-2.0, 0.5));
  EXPECT_TRUE(std::isfinite(result.Value));
  EXPECT_LE(result.X[0] + result.X[1], 1.0);
  EXPECT_LT(result.Value, result.InitialValue);
  EXPECT_LT(result.Value, -0.9) << "the search stopped far from the edge of the domain";
  EXPECT_FALSE(result.Converged) << "the gradient never vanishes here";
}

TEST(HagerZhang, AnUndefinedStartIsReturnedAsItIs)
{
  int calls = 0;
  auto undefined = [&calls](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    ++calls;
    g = x;
    return std::numeric_limits<double>::infinity();
  };
  const Eigen::Vector2d start(1.0, 2.0);
  const vi::ConjugateGradientResult result = vi::MinimizeHagerZhang(undefined, start);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(result.X, Eigen::VectorXd(start));
  EXPECT_FALSE(result.Converged);
  EXPECT_EQ(result.Iterations, 0);
}

TEST(HagerZhang, IterationCapIsRespectedAndThenNotConverged)
{
  auto rosenbrock = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g.resize(2);
    g[0] = -400.0 * x[0] * (x[1] - x[0] * x[0]) - 2.0 * (1.0 - x[0]);
    g[1] = 200.0 * (x[1] - x[0] * x[0]);
    return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
  };
  vi::ConjugateGradientOptions unlimited;
  unlimited.MaximumIterations = 500;
  const vi::ConjugateGradientResult full = vi::MinimizeHagerZhang(rosenbrock, Eigen::Vector2d(-1.2, 1.0), unlimited);
  ASSERT_TRUE(full.Converged);
  ASSERT_GT(full.Iterations, 5) << "the cap below must cut the run short";
  for (int cap : { 1, 2, 5 })
  {
    SCOPED_TRACE("cap " + std::to_string(cap));
    vi::ConjugateGradientOptions options;
    options.MaximumIterations = cap;
    const vi::ConjugateGradientResult capped = vi::MinimizeHagerZhang(rosenbrock, Eigen::Vector2d(-1.2, 1.0), options);
    EXPECT_LE(capped.Iterations, cap);
    EXPECT_FALSE(capped.Converged);
    EXPECT_LE(capped.Value, capped.InitialValue);
    EXPECT_GT(capped.Value, full.Value) << "stopped early, so not yet at the minimum";
  }
}
