// MuJoCo 2.2.2 (Debian's libmujoco): the model from an MJCF string (through a virtual file), a free
// body, elliptic friction cones, Newton solver, and MuJoCo's default soft contacts (solref 0.02 1,
// solimp 0.9 0.95 0.001): what the engine does when asked nothing special.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "probe.hpp"

namespace engines3d {
namespace {

std::string mjcf(const World3& w, double h) {
  char b[512];
  std::string xml = "<mujoco><option timestep=\"";
  std::snprintf(b, sizeof b, "%.17g", h);
  xml += b;
  xml += "\" gravity=\"0 0 0\" cone=\"elliptic\" integrator=\"Euler\"/><worldbody>";
  for (const StaticBox& s : w.statics) {
    std::snprintf(b, sizeof b, "<geom type=\"box\" pos=\"%.17g %.17g %.17g\" size=\"%.17g %.17g %.17g\" friction=\"%.17g 0.005 0.0001\"/>",
                  s.centre[0], s.centre[1], s.centre[2], s.half[0], s.half[1], s.half[2], w.mu);
    xml += b;
  }
  std::snprintf(b, sizeof b, "<body name=\"body\"><freejoint/><geom type=\"box\" size=\"%.17g %.17g %.17g\" mass=\"1\" friction=\"%.17g 0.005 0.0001\"/></body>",
                w.body_half[0], w.body_half[1], w.body_half[2], w.mu);
  xml += b;
  xml += "</worldbody></mujoco>";
  return xml;
}

class MujocoProbe final : public Probe {
 public:
  explicit MujocoProbe(const World3& w) : world_(w) {}
  ~MujocoProbe() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }
  void place(const Vec3& p, const Quat& q) override {
    ensure(h_ > 0 ? h_ : 0.01);
    mj_resetData(m_, d_);
    for (int i = 0; i < 3; ++i) d_->qpos[i] = p[i];
    for (int i = 0; i < 4; ++i) d_->qpos[3 + i] = q[i];
    mj_forward(m_, d_);
  }
  void substep(const Vec3& v, const Vec3& w, double h) override {
    if (h != h_) {  // the timestep is the model's: rebuild for another one, keeping the state
      Vec3 p;
      Quat q;
      pose(p, q);
      ensure(h);
      for (int i = 0; i < 3; ++i) d_->qpos[i] = p[i];
      for (int i = 0; i < 4; ++i) d_->qpos[3 + i] = q[i];
    }
    // A free joint's velocity: linear in the world frame, angular in the body's frame.
    for (int i = 0; i < 3; ++i) d_->qvel[i] = v[i];
    double local[3];
    const mjtNum* R = d_->xmat + 9 * 1;  // body 1's rotation (world from body), row-major
    for (int i = 0; i < 3; ++i) local[i] = R[0 + i] * w[0] + R[3 + i] * w[1] + R[6 + i] * w[2];
    for (int i = 0; i < 3; ++i) d_->qvel[3 + i] = local[i];
    mj_step(m_, d_);
  }
  void pose(Vec3& p, Quat& q) const override {
    for (int i = 0; i < 3; ++i) p[i] = d_->qpos[i];
    for (int i = 0; i < 4; ++i) q[i] = d_->qpos[3 + i];
  }

 private:
  void ensure(double h) {
    if (m_ && h == h_) return;
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
    const std::string xml = mjcf(world_, h);
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, "probe.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "probe.xml")], xml.data(), xml.size());
    char error[1000] = "";
    m_ = mj_loadXML("probe.xml", &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    if (!m_) throw std::runtime_error(std::string("mujoco: ") + error);
    d_ = mj_makeData(m_);
    h_ = h;
  }
  World3 world_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  double h_ = 0.0;
};

}  // namespace

std::unique_ptr<Probe> make_mujoco_probe(const World3& world) { return std::make_unique<MujocoProbe>(world); }

}  // namespace engines3d
