// The fast marching's indexed min-heap against a sorted reference: random
// keys, random decreases, interleaved pops; every slot kept up to date.
#include "viIndexedHeap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace
{
struct VectorSlots
{
  std::vector<std::uint32_t>* Slots;
  std::uint32_t& operator()(std::uint32_t item) const { return (*this->Slots)[item]; }
};
using Heap = vi::IndexedHeap<float, VectorSlots>;

// The reference: (key, item) pairs in order; of equal keys any may pop.
using Reference = std::set<std::pair<float, std::uint32_t>>;

void ExpectSameTop(const Heap& heap, const Reference& reference)
{
  ASSERT_EQ(heap.Size(), reference.size());
  if (!reference.empty())
  {
    EXPECT_EQ(heap.TopKey(), reference.begin()->first);
  }
}
} // namespace

TEST(IndexedHeap, PopsInKeyOrderThroughPushesAndDecreases)
{
  std::mt19937 random(7);
  const std::uint32_t items = 5000;
  std::vector<std::uint32_t> slots(items, vi::HeapSlot::NotQueued);
  Heap heap(VectorSlots{ &slots });
  Reference reference;
  std::vector<float> key(items, 0.0f);
  // Keys on a coarse grid, so that many are equal.
  std::uniform_int_distribution<int> coarse(0, 400);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uint32_t pushed = 0;
  std::vector<float> popped;
  while (pushed < items || !reference.empty())
  {
    const double action = unit(random);
    if (pushed < items && action < 0.4)
    {
      key[pushed] = 0.25f * static_cast<float>(coarse(random));
      heap.Push(pushed, key[pushed]);
      reference.emplace(key[pushed], pushed);
      ++pushed;
    }
    else if (!reference.empty() && action < 0.8)
    {
      // Lower a random queued item's key (sometimes to an equal key).
      auto it = reference.lower_bound({ 0.25f * static_cast<float>(coarse(random)), 0 });
      if (it == reference.end())
      {
        it = reference.begin();
      }
      const std::uint32_t item = it->second;
      const float lower = std::max(0.0f, key[item] - 0.25f * static_cast<float>(coarse(random) % 8));
      reference.erase(it);
      key[item] = lower;
      reference.emplace(lower, item);
      heap.DecreaseKey(item, lower);
    }
    else if (!reference.empty())
    {
      const float least = reference.begin()->first;
      const std::uint32_t item = heap.Pop();
      ASSERT_EQ(key[item], least) << "popped item " << item << " is not of least key";
      ASSERT_EQ(reference.erase({ key[item], item }), 1u) << "item " << item << " was not queued";
      EXPECT_EQ(slots[item], vi::HeapSlot::Popped);
      popped.push_back(key[item]);
    }
    ExpectSameTop(heap, reference);
    // Every queued item's slot says where it is: a lowered key moves the
    // right entry.
    for (const auto& [k, item] : reference)
    {
      ASSERT_LT(slots[item], heap.Size()) << "item " << item;
    }
  }
  EXPECT_TRUE(heap.Empty());
  EXPECT_EQ(popped.size(), static_cast<std::size_t>(items));
  for (std::uint32_t item = 0; item < items; ++item)
  {
    EXPECT_EQ(slots[item], vi::HeapSlot::Popped) << "item " << item;
  }
}

TEST(IndexedHeap, DrainsAsTheSortedKeys)
{
  // All pushed, a third lowered, then drained: the pops are exactly the
  // final keys, sorted.
  std::mt19937 random(11);
  std::uniform_real_distribution<float> keys(0.0f, 100.0f);
  const std::uint32_t items = 20000;
  std::vector<std::uint32_t> slots(items, vi::HeapSlot::NotQueued);
  Heap heap(VectorSlots{ &slots });
  std::vector<float> key(items);
  for (std::uint32_t item = 0; item < items; ++item)
  {
    key[item] = keys(random);
    heap.Push(item, key[item]);
  }
  for (std::uint32_t n = 0; n < items / 3; ++n)
  {
    const std::uint32_t item = random() % items;
    key[item] *= std::uniform_real_distribution<float>(0.0f, 1.0f)(random);
    heap.DecreaseKey(item, key[item]);
  }
  std::vector<float> expected = key;
  std::sort(expected.begin(), expected.end());
  std::vector<float> drained;
  std::vector<char> seen(items, 0);
  while (!heap.Empty())
  {
    const float top = heap.TopKey();
    const std::uint32_t item = heap.Pop();
    EXPECT_EQ(key[item], top);
    EXPECT_FALSE(seen[item]) << "item " << item << " popped twice";
    seen[item] = 1;
    drained.push_back(key[item]);
  }
  EXPECT_EQ(drained, expected);
}
