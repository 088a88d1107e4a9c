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
}
}  // namespace

void put_rows(ByteWriter& w, const StateRows& rows, Raw raw) {
  each_array(rows, [&](const auto& a) { w.put_array(a); });
  w.put(rows.dropped);
  if (raw == Raw::kWith) w.put_array(rows.raw);
}

void get_rows(ByteReader& r, StateRows& rows, Raw raw) {
  each_array(rows, [&](auto& a) { r.get_array(a); });
  rows.dropped = r.get<std::uint32_t>();
  if (raw == Raw::kWith)
    r.get_array(rows.raw);
  else
    rows.raw = {};
}

}  // namespace cmdp::cluster
