// ODE 0.16 (Debian's libode, double precision): dWorldStep (the exact LCP solver, not QuickStep),
// box geoms in a simple space, contacts with the pyramid friction approximation dContactApprox1
// (friction bounded by mu times the normal force) and no softness beyond ODE's defaults.
#include <ode/ode.h>

#include <mutex>

#include "probe.hpp"

namespace engines3d {
namespace {

std::once_flag g_init;

class OdeProbe final : public Probe {
 public:
  explicit OdeProbe(const World3& w) : mu_(w.mu) {
    std::call_once(g_init, [] { dInitODE2(0); });
    dAllocateODEDataForThread(dAllocateMaskAll);
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, 0);
    space_ = dSimpleSpaceCreate(nullptr);
    contacts_ = dJointGroupCreate(0);
    for (const StaticBox& s : w.statics) {
      dGeomID g = dCreateBox(space_, 2 * s.half[0], 2 * s.half[1], 2 * s.half[2]);
      dGeomSetPosition(g, s.centre[0], s.centre[1], s.centre[2]);
    }
    body_ = dBodyCreate(world_);
    dMass m;
    dMassSetBoxTotal(&m, 1.0, 2 * w.body_half[0], 2 * w.body_half[1], 2 * w.body_half[2]);
    dBodySetMass(body_, &m);
    dBodySetAutoDisableFlag(body_, 0);
    geom_ = dCreateBox(space_, 2 * w.body_half[0], 2 * w.body_half[1], 2 * w.body_half[2]);
    dGeomSetBody(geom_, body_);
  }
  ~OdeProbe() override {
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
  }

  void place(const Vec3& p, const Quat& q) override {
    dBodySetPosition(body_, p[0], p[1], p[2]);
    const dQuaternion r = {q[0], q[1], q[2], q[3]};
    dBodySetQuaternion(body_, r);
    dBodySetLinearVel(body_, 0, 0, 0);
    dBodySetAngularVel(body_, 0, 0, 0);
  }
  void substep(const Vec3& v, const Vec3& w, double h) override {
    dBodySetLinearVel(body_, v[0], v[1], v[2]);
    dBodySetAngularVel(body_, w[0], w[1], w[2]);
    dSpaceCollide(space_, this, &OdeProbe::near);
    dWorldStep(world_, h);
    dJointGroupEmpty(contacts_);
  }
  void pose(Vec3& p, Quat& q) const override {
    const dReal* x = dBodyGetPosition(body_);
    const dReal* r = dBodyGetQuaternion(body_);
    p = {x[0], x[1], x[2]};
    q = {r[0], r[1], r[2], r[3]};
  }

 private:
  static void near(void* self, dGeomID a, dGeomID b) {
    auto* me = static_cast<OdeProbe*>(self);
    if (a != me->geom_ && b != me->geom_) return;  // static against static
    constexpr int kMax = 8;
    dContact c[kMax];
    const int n = dCollide(a, b, kMax, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      c[i].surface.mode = dContactApprox1;
      c[i].surface.mu = me->mu_;
      dJointID j = dJointCreateContact(me->world_, me->contacts_, &c[i]);
      dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
    }
  }
  double mu_;
  dWorldID world_;
  dSpaceID space_;
  dJointGroupID contacts_;
  dBodyID body_;
  dGeomID geom_;
};

}  // namespace

std::unique_ptr<Probe> make_ode_probe(const World3& world) { return std::make_unique<OdeProbe>(world); }

}  // namespace engines3d
