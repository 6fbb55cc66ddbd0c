// A binary min-heap of items (32-bit ids) by key that knows where each item
// sits in it, so that lowering an item's key moves that item up instead of
// adding a stale second entry: the fast marching of the centerlines lowers
// keys far more often than it pops. Where an item's position is stored is
// the caller's choice (a functor returning a reference to it), so that the
// fast marching keeps it next to the item's arrival time, one cache line
// per visit; the keys are copied into the entries, so that sifting compares
// neighbouring memory.
#ifndef viIndexedHeap_h
#define viIndexedHeap_h

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace vi
{

// The values a position slot holds besides a position in the heap; heap
// positions stay below both (a heap holds fewer than 2^32 - 2 items).
struct HeapSlot
{
  static constexpr std::uint32_t NotQueued = std::numeric_limits<std::uint32_t>::max(); // never pushed
  static constexpr std::uint32_t Popped = NotQueued - 1;                                // pushed, then popped
};

// `SlotOf`: std::uint32_t& (std::uint32_t item), the item's position slot,
// which the heap keeps up to date while the item is in it and sets to
// HeapSlot::Popped when it leaves. Of equal keys, which pops first depends
// only on the order of the calls, so that results repeat exactly.
template <typename KeyType, typename SlotOf>
class IndexedHeap
{
public:
  explicit IndexedHeap(SlotOf slotOf)
    : Slot(std::move(slotOf))
  {
  }

  bool Empty() const { return this->Heap.empty(); }
  std::size_t Size() const { return this->Heap.size(); }
  const KeyType& TopKey() const { return this->Heap.front().Key; }

  // `item` is not in the heap.
  void Push(std::uint32_t item, KeyType key)
  {
    this->Heap.push_back({ key, item });
    this->Up(this->Heap.size() - 1);
  }

  // `item` is in the heap, and `key` is not above its key there.
  void DecreaseKey(std::uint32_t item, KeyType key)
  {
    const std::size_t at = this->Slot(item);
    this->Heap[at].Key = key;
    this->Up(at);
  }

  // Removes and returns the item of least key; the heap is not empty.
  std::uint32_t Pop()
  {
    const std::uint32_t top = this->Heap.front().Item;
    this->Slot(top) = HeapSlot::Popped;
    const Entry last = this->Heap.back();
    this->Heap.pop_back();
    if (!this->Heap.empty())
    {
      this->Down(last);
    }
    return top;
  }

private:
  struct Entry
  {
    KeyType Key;
    std::uint32_t Item;
  };

  void Up(std::size_t at)
  {
    const Entry e = this->Heap[at];
    while (at > 0)
    {
      const std::size_t parent = (at - 1) / 2;
      if (!(e.Key < this->Heap[parent].Key))
      {
        break;
      }
      this->Place(this->Heap[parent], at);
      at = parent;
    }
    this->Place(e, at);
  }

  // Sifts `e` down from the top.
  void Down(const Entry& e)
  {
    const std::size_t n = this->Heap.size();
    std::size_t at = 0;
    for (;;)
    {
      std::size_t child = 2 * at + 1;
      if (child >= n)
      {
        break;
      }
      if (child + 1 < n && this->Heap[child + 1].Key < this->Heap[child].Key)
      {
        ++child;
      }
      if (!(this->Heap[child].Key < e.Key))
      {
        break;
      }
      this->Place(this->Heap[child], at);
      at = child;
    }
    this->Place(e, at);
  }

  void Place(const Entry& e, std::size_t at)
  {
    this->Heap[at] = e;
    this->Slot(e.Item) = static_cast<std::uint32_t>(at);
  }

  SlotOf Slot;
  std::vector<Entry> Heap;
};

} // namespace vi

#endif
