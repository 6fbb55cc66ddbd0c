// Union-find over vertex or triangle ids, with path halving. Each set is
// represented by its smallest member, so that results do not depend on the
// order of the joins: the split's sides and the integrity check's
// components come out the same however the mesh is traversed.
#ifndef viDisjointSets_h
#define viDisjointSets_h

#include <vtkType.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace vi
{

class DisjointSets
{
public:
  // Requires size < 2^32: 32-bit parents halve the memory traffic against
  // vtkIdType on any mesh this runs on.
  explicit DisjointSets(std::size_t size)
    : Parent(size)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0u);
  }

  std::size_t Size() const { return this->Parent.size(); }

  // The smallest member of the set of `v`.
  vtkIdType Find(vtkIdType v) { return this->Root(static_cast<std::uint32_t>(v)); }

  void Join(vtkIdType a, vtkIdType b)
  {
    const std::uint32_t ra = this->Root(static_cast<std::uint32_t>(a));
    const std::uint32_t rb = this->Root(static_cast<std::uint32_t>(b));
    if (ra != rb)
    {
      this->Parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }

private:
  std::uint32_t Root(std::uint32_t v)
  {
    while (this->Parent[v] != v)
    {
      this->Parent[v] = this->Parent[this->Parent[v]];
      v = this->Parent[v];
    }
    return v;
  }

  std::vector<std::uint32_t> Parent;
};

} // namespace vi

#endif
