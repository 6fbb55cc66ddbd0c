#include "viRingStitch.h"

#include <cmath>

namespace vi
{

std::vector<Triangle> StitchRings(const Ring& from, const Ring& to)
{
  constexpr double TwoPi = 6.283185307179586;
  const std::size_t na = from.Ids.size(), nb = to.Ids.size();
  std::vector<Triangle> band;
  band.reserve(na + nb);
  // Angles past the end wrap to the start plus a full turn.
  auto angleA = [&](std::size_t i) { return i < na ? from.Angles[i] : from.Angles[i - na] + TwoPi; };
  auto angleB = [&](std::size_t k) { return k < nb ? to.Angles[k] : to.Angles[k - nb] + TwoPi; };
  auto idA = [&](std::size_t i) { return from.Ids[i % na]; };
  auto idB = [&](std::size_t k) { return to.Ids[k % nb]; };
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

} // namespace vi
