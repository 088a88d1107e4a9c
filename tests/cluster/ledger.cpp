// Rank 0's ledger of a distributed job and the pieces' byte codec, without MPI: what the dealing
// loop (src/cluster/dealing.cpp) relies on.
#include "cluster/ledger.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "cluster/row_codec.hpp"

using namespace cmdp;
using namespace cmdp::cluster;

namespace {
// Chunks of `sizes` states, back to back from state `first`.
std::vector<RowChunk> chunks(std::size_t first, const std::vector<std::size_t>& sizes) {
  std::vector<RowChunk> out;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    RowChunk c;
    c.index = k;
    c.begin = first;
    c.end = first + sizes[k];
    first = c.end;
    out.push_back(c);
  }
  return out;
}

PieceCost cost(std::uint64_t calls, double seconds) {
  PieceCost c;
  c.stats.calls = calls;
  c.stats.engine_calls = calls / 2;
  c.seconds = seconds;
  return c;
}
}  // namespace

TEST(Ledger, DealsEveryItemOnceInOrderWithoutStraddlingAChunk) {
  std::vector<std::size_t> completed;
  Ledger ledger(chunks(10, {5, 3, 7}), [&](RowChunk& c) { completed.push_back(c.index); });
  EXPECT_EQ(ledger.total(), 15u);
  std::vector<int> seen(25, 0);
  std::size_t expect_next = 10;
  for (;;) {
    const Ledger::Piece p = ledger.take(4);
    if (p.empty()) break;
    EXPECT_EQ(p.begin, expect_next) << "pieces come in order";
    const RowChunk& c = ledger.chunks()[p.chunk];
    EXPECT_GE(p.begin, c.begin);
    EXPECT_LE(p.end, c.end) << "a piece stays within its chunk";
    EXPECT_LE(p.end - p.begin, 4u);
    EXPECT_EQ(ledger.chunk_of(p.begin), p.chunk);
    for (std::size_t i = p.begin; i < p.end; ++i) ++seen[i];
    expect_next = p.end;
    EXPECT_FALSE(ledger.all_done());
    ledger.complete(p, cost(p.end - p.begin, 0.5));
  }
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], i >= 10 && i < 25 ? 1 : 0) << i;
  EXPECT_TRUE(ledger.all_done());
  EXPECT_EQ(ledger.left(), 0u);
  EXPECT_EQ(completed, (std::vector<std::size_t>{0, 1, 2}));
  // Each chunk carries what its pieces cost.
  EXPECT_EQ(ledger.chunks()[2].stats.calls, 7u);
  EXPECT_DOUBLE_EQ(ledger.chunks()[0].compute_s, 1.0);  // pieces of 4 and 1
  EXPECT_TRUE(ledger.take(4).empty()) << "and nothing after the end";
}

TEST(Ledger, AChunkIsCompleteOnlyOnceItsLastPieceIsIn) {
  std::vector<std::size_t> completed;
  Ledger ledger(chunks(0, {4, 4}), [&](RowChunk& c) { completed.push_back(c.index); });
  const Ledger::Piece a = ledger.take(2), b = ledger.take(2), c = ledger.take(2);
  EXPECT_EQ(ledger.left(), 2u);
  ledger.complete(b, cost(1, 0));  // out of order, as workers answer
  ledger.complete(c, cost(1, 0));
  EXPECT_TRUE(completed.empty()) << "chunk 0 still misses its first piece";
  ledger.complete(a, cost(1, 0));
  EXPECT_EQ(completed, std::vector<std::size_t>{0});
  EXPECT_FALSE(ledger.all_done());
  ledger.complete(ledger.take(8), cost(1, 0));
  EXPECT_EQ(completed, (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(ledger.all_done());
}

TEST(Ledger, ConcurrentTakersCoverEveryItemExactlyOnce) {
  std::vector<std::size_t> completed;
  std::mutex m;
  Ledger ledger(chunks(0, {37, 64, 1, 90}), [&](RowChunk& c) {
    std::lock_guard<std::mutex> lock(m);
    completed.push_back(c.index);
  });
  std::vector<std::atomic<int>> seen(192);
  std::vector<std::thread> takers;
  for (int t = 0; t < 4; ++t)
    takers.emplace_back([&, t] {
      for (;;) {
        const Ledger::Piece p = ledger.take(static_cast<std::size_t>(t + 1));
        if (p.empty()) return;
        for (std::size_t i = p.begin; i < p.end; ++i) ++seen[i];
        ledger.complete(p, cost(p.end - p.begin, 0.0));
      }
    });
  for (auto& th : takers) th.join();
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i].load(), 1) << i;
  EXPECT_TRUE(ledger.all_done());
  std::sort(completed.begin(), completed.end());
  EXPECT_EQ(completed, (std::vector<std::size_t>{0, 1, 2, 3}));
  std::uint64_t calls = 0;
  for (const RowChunk& c : ledger.chunks()) calls += c.stats.calls;
  EXPECT_EQ(calls, 192u);
}

TEST(Ledger, AnEmptyJobIsDoneAtOnce) {
  Ledger ledger({}, nullptr);
  EXPECT_TRUE(ledger.take(3).empty());
  EXPECT_TRUE(ledger.all_done());
}

TEST(RowCodec, RowsRoundTripWithOrWithoutTheirStoredOutcomes) {
  StateRows rows;
  rows.action = {0, 3, -1};
  rows.count = {2, 1, 1};
  rows.next = {7, 9, 4, 11};
  rows.prob = {0.25f, 0.75f, 1.0f, 1.0f};
  rows.tau = {1.0f, 1.0f, 1.0f, 3.5f};
  rows.option_targets = {11};
  rows.dropped = 2;
  rows.raw = {0.1f, 0.2f, 0.3f, 1.0f};
  ByteWriter w;
  put_rows(w, rows, Raw::kWith);
  put_rows(w, rows, Raw::kWithout);
  ByteReader r(w.bytes.data(), w.bytes.size());
  StateRows a, b;
  b.raw = {9.0f};
  get_rows(r, a, Raw::kWith);
  get_rows(r, b, Raw::kWithout);
  EXPECT_TRUE(r.done());
  for (const StateRows* x : {&a, &b}) {
    EXPECT_EQ(x->action, rows.action);
    EXPECT_EQ(x->count, rows.count);
    EXPECT_EQ(x->next, rows.next);
    EXPECT_EQ(x->prob, rows.prob);
    EXPECT_EQ(x->tau, rows.tau);
    EXPECT_EQ(x->option_targets, rows.option_targets);
    EXPECT_EQ(x->dropped, 2u);
  }
  EXPECT_EQ(a.raw, rows.raw);
  EXPECT_TRUE(b.raw.empty()) << "read without them: none, not the old ones";
}

TEST(RowCodec, ATruncatedOrPaddedMessageIsRefused) {
  StateRows rows;
  rows.next = {1, 2, 3};
  ByteWriter w;
  put_rows(w, rows, Raw::kWith);
  for (std::size_t cut = 0; cut < w.bytes.size(); ++cut) {
    ByteReader r(w.bytes.data(), cut);
    StateRows out;
    EXPECT_THROW(get_rows(r, out, Raw::kWith), std::runtime_error) << cut;
  }
  // An array length beyond the message is refused before anything is allocated for it.
  ByteWriter huge;
  huge.put<std::uint64_t>(std::uint64_t{1} << 60);
  ByteReader r(huge.bytes.data(), huge.bytes.size());
  std::vector<std::uint32_t> v;
  EXPECT_THROW(r.get_array(v), std::runtime_error);
}
