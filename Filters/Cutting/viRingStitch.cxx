#include "viRingStitch.h"

#include <cmath>

namespace vi
{
namespace
{

// The angular-distance rule over na and nb steps along the two rings;
// `angleA(i)` and `angleB(k)` for i <= na, k <= nb, ids likewise.
template <class AngleA, class AngleB, class IdA, class IdB>
std::vector<Triangle> Stitch(std::size_t na, std::size_t nb, AngleA angleA, AngleB angleB, IdA idA, IdB idB)
{
  std::vector<Triangle> band;
  band.reserve(na + nb);
  std::size_t i = 0, k = 0;
  while (i < na || k < nb)
  {
    const bool advanceA = k >= nb || (i < na && angleA(i + 1) <= angleB(k + 1));
    if (advanceA)
    {
      band.push_back({ idA(i + 1), idA(i), idB(k) });
      ++i;
    }
    else
    {
      band.push_back({ idB(k), idB(k + 1), idA(i) });
      ++k;
    }
  }
  return band;
}

} // namespace

std::vector<Triangle> StitchRings(const Ring& from, const Ring& to)
{
  constexpr double TwoPi = 6.283185307179586;
  const std::size_t na = from.Ids.size(), nb = to.Ids.size();
  // Angles past the end wrap to the start plus a full turn.
  return Stitch(
    na, nb, [&](std::size_t i) { return i < na ? from.Angles[i] : from.Angles[i - na] + TwoPi; },
    [&](std::size_t k) { return k < nb ? to.Angles[k] : to.Angles[k - nb] + TwoPi; },
    [&](std::size_t i) { return from.Ids[i % na]; }, [&](std::size_t k) { return to.Ids[k % nb]; });
}

std::vector<Triangle> StitchArcs(const Ring& from, const Ring& to)
{
  return Stitch(
    from.Ids.size() - 1, to.Ids.size() - 1, [&](std::size_t i) { return from.Angles[i]; },
    [&](std::size_t k) { return to.Angles[k]; }, [&](std::size_t i) { return from.Ids[i]; },
    [&](std::size_t k) { return to.Ids[k]; });
}

} // namespace vi
