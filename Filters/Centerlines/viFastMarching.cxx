#include "viFastMarching.h"

#include "viIndexedHeap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vi
{
namespace
{
constexpr float Infinity = std::numeric_limits<float>::infinity();

// The fast-marching state of a stored voxel, together so that a visit to
// a neighbour costs one cache line. Slot is the voxel's position in the
// heap, or one of the values below.
struct MarchState
{
  static constexpr std::uint32_t Unreached = HeapSlot::NotQueued;
  static constexpr std::uint32_t Known = HeapSlot::Popped;
  static constexpr std::uint32_t Excluded = HeapSlot::Popped - 1; // not in the lumen
  float Time = Infinity;
  std::uint32_t Slot = Unreached;
};
static_assert(VoxelModel::StoredLimit <= MarchState::Excluded, "heap positions stay below the sentinels");

// The time at which the front reaches a voxel whose known neighbours along
// the three axes are at times a[0] <= a[1] <= a[2], at speed 1 / h: the
// solution of sum (T - a_i)^2 = h^2 over the a_i below T.
float ArrivalFrom(const float a[3], float h)
{
  float value = a[0] + h;
  for (int used = 2; used <= 3; ++used)
  {
    if (value <= a[used - 1])
    {
      break;
    }
    float sum = 0.0f, sum2 = 0.0f;
    for (int i = 0; i < used; ++i)
    {
      sum += a[i];
      sum2 += a[i] * a[i];
    }
    const float discriminant = sum * sum - used * (sum2 - h * h);
    if (discriminant < 0.0f)
    {
      break;
    }
    value = (sum + std::sqrt(discriminant)) / used;
  }
  return value;
}

class FastMarching
{
public:
  explicit FastMarching(const VoxelModel& model)
    : Model(model)
    , State(model.Stored())
    , Trial(SlotOf{ &this->State })
  {
    for (std::size_t s = 0; s < this->State.size(); ++s)
    {
      if (!(model.Flags[s] & VoxelModel::Lumen))
      {
        this->State[s].Slot = MarchState::Excluded;
      }
    }
  }

  std::vector<float> Run(const std::vector<std::size_t>& seeds)
  {
    for (std::size_t s : seeds)
    {
      this->State[s].Time = 0.0f;
      this->Trial.Push(static_cast<std::uint32_t>(s), 0.0f);
    }
    while (!this->Trial.Empty())
    {
      const std::uint32_t popped = this->Trial.Pop();
      const float poppedTime = this->State[popped].Time;
      const Voxel at = this->Model.At(popped);
      for (int axis = 0; axis < 3; ++axis)
      {
        for (int step : { -1, 1 })
        {
          Voxel next = at;
          next[axis] += step;
          this->Update(next, axis, step, poppedTime);
        }
      }
    }
    std::vector<float> arrival(this->State.size());
    for (std::size_t s = 0; s < this->State.size(); ++s)
    {
      arrival[s] = this->State[s].Time;
    }
    return arrival;
  }

private:
  struct SlotOf
  {
    std::vector<MarchState>* State;
    std::uint32_t& operator()(std::uint32_t v) const { return (*this->State)[v].Slot; }
  };

  float KnownTime(const Voxel& v) const
  {
    const std::size_t s = this->Model.Find(v);
    return s != VoxelModel::NotStored && this->State[s].Slot == MarchState::Known ? this->State[s].Time : Infinity;
  }

  // Lowers the time of `next`, reached from the popped voxel one `step`
  // along `axis`, when the known voxels around it give a lower one.
  void Update(const Voxel& next, int axis, int step, float poppedTime)
  {
    const std::size_t n = this->Model.Find(next);
    if (n == VoxelModel::NotStored || this->State[n].Slot == MarchState::Known ||
      this->State[n].Slot == MarchState::Excluded)
    {
      return;
    }
    // The smallest known value along each axis, in increasing order;
    // along `axis`, the popped voxel is one of the two.
    float a[3];
    for (int b = 0; b < 3; ++b)
    {
      Voxel side = next;
      side[b] += b == axis ? step : -1;
      a[b] = this->KnownTime(side);
      if (b == axis)
      {
        a[b] = std::min(a[b], poppedTime);
      }
      else
      {
        side[b] += 2;
        a[b] = std::min(a[b], this->KnownTime(side));
      }
    }
    std::sort(a, a + 3);
    const float value = ArrivalFrom(a, 1.0f / std::max(this->Model.Wall2[n], 0.25f));
    MarchState& state = this->State[n];
    if (value < state.Time)
    {
      state.Time = value;
      if (state.Slot == MarchState::Unreached)
      {
        this->Trial.Push(static_cast<std::uint32_t>(n), value);
      }
      else
      {
        this->Trial.DecreaseKey(static_cast<std::uint32_t>(n), value);
      }
    }
  }

  const VoxelModel& Model;
  std::vector<MarchState> State;
  IndexedHeap<float, SlotOf> Trial;
};
} // namespace

std::vector<float> MarchFrom(const std::vector<std::size_t>& seeds, const VoxelModel& model)
{
  return FastMarching(model).Run(seeds);
}

} // namespace vi
