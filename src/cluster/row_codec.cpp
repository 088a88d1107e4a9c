#include "cluster/row_codec.hpp"

namespace cmdp::cluster {

void put_rows(ByteWriter& w, const StateRows& rows) {
  w.put_array(rows.action);
  w.put_array(rows.count);
  w.put_array(rows.next);
  w.put_array(rows.prob);
  w.put_array(rows.tau);
  w.put_array(rows.option_targets);
  w.put(rows.dropped);
  w.put_array(rows.raw);
}

void get_rows(ByteReader& r, StateRows& rows) {
  r.get_array(rows.action);
  r.get_array(rows.count);
  r.get_array(rows.next);
  r.get_array(rows.prob);
  r.get_array(rows.tau);
  r.get_array(rows.option_targets);
  rows.dropped = r.get<std::uint32_t>();
  r.get_array(rows.raw);
}

}  // namespace cmdp::cluster
