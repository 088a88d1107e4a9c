#include "cluster/row_codec.hpp"

namespace cmdp::cluster {
namespace {
// Every array of a state's rows, in message order (one list for writing and reading).
template <class Rows, class Fn>
void each_array(Rows& rows, Fn&& fn) {
  fn(rows.action);
  fn(rows.count);
  fn(rows.next);
  fn(rows.prob);
  fn(rows.tau);
  fn(rows.option_targets);
  fn(rows.raw);
}
}  // namespace

void put_rows(ByteWriter& w, const StateRows& rows) {
  each_array(rows, [&](const auto& a) { w.put_array(a); });
  w.put(rows.dropped);
}

void get_rows(ByteReader& r, StateRows& rows) {
  each_array(rows, [&](auto& a) { r.get_array(a); });
  rows.dropped = r.get<std::uint32_t>();
}

}  // namespace cmdp::cluster
