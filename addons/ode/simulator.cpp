#include "simulator.h"

#include <muParser.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>

#include "grl/core/log.h"
#include "grl/core/text.h"

namespace grl::ode {
namespace {

constexpr const char* kNameChars =
    "0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.@~";

// ODE reports problems through global handlers. Fatal ones (errors, debug checks) would abort
// the process: they throw instead. Messages (e.g. LCP trouble) are kept and raised by the
// simulator after the step, so integration never goes on silently after a problem.
thread_local std::string ode_message;

std::string format_va(const char* fmt, va_list ap) {
  char buf[1024];
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  return buf;
}

void ode_error_handler(int num, const char* msg, va_list ap) {
  throw Error("ODE error " + std::to_string(num) + ": " + format_va(msg, ap));
}

void ode_message_handler(int num, const char* msg, va_list ap) {
  if (ode_message.empty())
    ode_message = "ODE message " + std::to_string(num) + ": " + format_va(msg, ap);
}

void init_ode() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(ode_error_handler);
    dSetDebugHandler(ode_error_handler);
    dSetMessageHandler(ode_message_handler);
  });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

Mat3 to_eigen(const dReal* r) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i * 4 + j];
  return m;
}

void to_ode(const Mat3& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0;
  }
}

Vec3 to_eigen3(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

Vec3 read_vec(const XmlNode& n, const char* x, const char* y, const char* z, double fallback,
              bool required) {
  if (required) return Vec3(n.number(x), n.number(y), n.number(z));
  return Vec3(n.number(x, fallback), n.number(y, fallback), n.number(z, fallback));
}

// The perturbation the reference adds to the start angles of the Leo walker's bodies when
// randomising (facts section 6); zero for bodies with other names.
std::map<std::string, double> leo_perturbation(Rng* rng) {
  auto sym = [rng](double a) { return rng->uniform(-a, a); };
  const double t = sym(0.0873), u = sym(0.0873), u2 = sym(0.0873);
  std::map<std::string, double> m;
  m["torso"] = t;
  m["upperlegleft"] = t + u;
  m["upperlegright"] = t + u2;
  m["lowerlegleft"] = m["upperlegleft"] + rng->uniform(0, 0.1745);
  m["lowerlegright"] = m["upperlegright"] + rng->uniform(0, 0.1745);
  m["footright"] = m["lowerlegright"] + sym(0.0873);
  m["arm"] = sym(0.0873);
  m["virtualBoom"] = 0;
  m["footleft"] = 0;
  return m;
}

bool has_leo_body(const Object& o) {
  static const std::set<std::string> names = {"torso",        "upperlegleft",  "upperlegright",
                                              "lowerlegleft", "lowerlegright", "footright",
                                              "arm"};
  for (const auto& b : o.bodies)
    if (names.count(b->name)) return true;
  return false;
}

}  // namespace

// --- Expression -----------------------------------------------------------------------------

Expression::Expression() = default;
Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

void Expression::compile(const std::string& text, Simulator* sim, bool uses_x,
                         const XmlNode& where) {
  text_ = text;
  parser_ = std::make_unique<mu::Parser>();
  x_ = std::make_unique<double>(0);
  previous_.clear();
  evaluated_ = false;
  try {
    parser_->DefineNameChars(kNameChars);
    parser_->SetExpr(text);
    const mu::varmap_type used = parser_->GetUsedVar();
    for (const auto& [name, unused] : used) {
      if (name == "x" && uses_x) {
        parser_->DefineVar(name, x_.get());
        continue;
      }
      const bool prev = name.size() > 1 && name.back() == '~';
      const std::string base = prev ? name.substr(0, name.size() - 1) : name;
      const double* value = sim ? sim->sensor(base) : nullptr;
      if (value == nullptr) {
        throw where.error("unknown name '" + name + "' in expression '" + text +
                          "' (expected a sensor such as object.joint.angle" +
                          std::string(uses_x ? " or x" : "") + ")");
      }
      if (prev) {
        previous_.push_back(Previous{value, 0});
        parser_->DefineVar(name, &previous_.back().value);
      } else {
        // muParser reads variables through non-const pointers but never writes them.
        parser_->DefineVar(name, const_cast<double*>(value));
      }
    }
    parser_->Eval();  // parses now, so syntax errors are reported at load
  } catch (const mu::Parser::exception_type& e) {
    throw where.error("bad expression '" + text + "': " + e.GetMsg());
  }
}

double Expression::eval(double x) {
  *x_ = x;
  if (!evaluated_) {
    for (Previous& p : previous_) p.value = *p.current;
    evaluated_ = true;
  }
  double r;
  try {
    r = parser_->Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw Error("expression '" + text_ + "': " + e.GetMsg());
  }
  for (Previous& p : previous_) p.value = *p.current;
  return r;
}

Mat3 RotationSpec::evaluate(Rng* rng, double* angle) {
  auto draw = [rng](Expression& e) { return e.eval(rng ? rng->uniform() : 0); };
  dMatrix3 r;
  if (kind == kAxisAngle) {
    const double ax = draw(values[0]), ay = draw(values[1]), az = draw(values[2]);
    double a = draw(values[3]);
    if (angle) a += *angle;
    dRFromAxisAndAngle(r, ax, ay, az, a);
  } else if (kind == kTwoAxes) {
    const double ax = draw(values[0]), ay = draw(values[1]), az = draw(values[2]);
    const double bx = draw(values[3]), by = draw(values[4]), bz = draw(values[5]);
    dRFrom2Axes(r, ax, ay, az, bx, by, bz);
  } else {
    dRSetIdentity(r);
  }
  return to_eigen(r);
}

namespace {

// Reads <rotation> or <orientation> under `n` (orientation wins).
RotationSpec read_rotation(const XmlNode& n, Simulator* sim, bool uses_x) {
  RotationSpec spec;
  auto comp = [&](Expression& e, const XmlNode& parent, const char* name) {
    e.compile(parent.str(name), sim, uses_x, parent);
  };
  if (const XmlNode* o = n.child("orientation")) {
    spec.kind = RotationSpec::kTwoAxes;
    const XmlNode& xa = o->section("Xaxis");
    const XmlNode& ya = o->section("Yaxis");
    comp(spec.values[0], xa, "x");
    comp(spec.values[1], xa, "y");
    comp(spec.values[2], xa, "z");
    comp(spec.values[3], ya, "x");
    comp(spec.values[4], ya, "y");
    comp(spec.values[5], ya, "z");
  } else if (const XmlNode* r = n.child("rotation")) {
    spec.kind = RotationSpec::kAxisAngle;
    const XmlNode& axis = r->section("axis");
    comp(spec.values[0], axis, "x");
    comp(spec.values[1], axis, "y");
    comp(spec.values[2], axis, "z");
    comp(spec.values[3], *r, "angle");
  }
  return spec;
}

}  // namespace

// --- Bodies, joints, objects ----------------------------------------------------------------

Vec3 Body::world_point(const Vec3& p) const {
  return to_eigen3(dBodyGetPosition(id)) + to_eigen(dBodyGetRotation(id)) * (p - cm);
}

double Joint::position() const {
  switch (type) {
    case kHinge:
      return dJointGetHingeAngle(id);
    case kSlider:
      return dJointGetSliderPosition(id);
    default:
      return 0;
  }
}

double Joint::rate() const {
  switch (type) {
    case kHinge:
      return dJointGetHingeAngleRate(id);
    case kSlider:
      return dJointGetSliderPositionRate(id);
    default:
      return 0;
  }
}

void Joint::add_effort(double effort) const {
  if (type == kHinge) dJointAddHingeTorque(id, effort);
  if (type == kSlider) dJointAddSliderForce(id, effort);
}

Body* Object::body(const std::string& n) const {
  for (const auto& b : bodies)
    if (b->name == n) return b.get();
  return nullptr;
}

Joint* Object::joint(const std::string& n) const {
  for (const auto& j : joints)
    if (j->name == n) return j.get();
  return nullptr;
}

Geom* Object::geom(const std::string& n) const {
  for (const auto& g : geoms)
    if (g->name == n) return g.get();
  return nullptr;
}

// --- Simulator ------------------------------------------------------------------------------

Simulator::Simulator(const XmlNode& ode, Rng* rng) : rng_(rng) {
  init_ode();
  world_ = dWorldCreate();
  contacts_ = dJointGroupCreate(0);
  try {
    step_time_ = ode.number("steptime");
    substeps_ = ode.integer("subsamplingfactor");
    if (!(step_time_ > 0)) throw ode.child("steptime")->error("expected a positive step time");
    if (substeps_ < 1)
      throw ode.child("subsamplingfactor")->error("expected at least one sub-step");
    h_ = step_time_ / substeps_;
    dWorldSetGravity(world_, ode.number("gravityX", 0), ode.number("gravityY", 0),
                     ode.number("gravityZ", 0));
    if (ode.has("globalK")) {
      kd(ode.number("globalK"), ode.number("globalD"), &world_erp_, &world_cfm_);
    } else {
      world_erp_ = ode.number("globalERP", 0.2);
      world_cfm_ = ode.number("globalCFM", 0);
    }
    dWorldSetERP(world_, world_erp_);
    dWorldSetCFM(world_, world_cfm_);
    delay_ = ode.number("actuationdelay", 0);
    if (delay_ < 0 || delay_ > step_time_)
      throw ode.child("actuationdelay")->error("expected a delay in [0, steptime]");
    if (delay_ > 0) {
      rest_steps_ = static_cast<int>(std::ceil(substeps_ * (step_time_ - delay_) / step_time_));
      delay_steps_ = static_cast<int>(std::ceil(substeps_ * delay_ / step_time_));
      rest_h_ = rest_steps_ > 0 ? (step_time_ - delay_) / rest_steps_ : 0;
      delay_h_ = (delay_ / delay_steps_);
    }
    for (const XmlNode* a : ode.all("anchor"))
      world_anchors_[a->str("name")] = read_vec(*a, "x", "y", "z", 0, false);
    for (const XmlNode* o : ode.all("object")) build_object(*o);
    if (const XmlNode* c = ode.child("collisions")) build_collisions(*c);
    // One collision pass at the loaded pose. A space keeps its geoms in a list, and ODE moves a
    // geom to the front when it moves after a pass (when it is clean); the list order is the
    // order in which contacts are found and so the order of the contact rows in the solver.
    // Every episode ends with a pass, so reset() finds all geoms clean and re-orders them the
    // same way each time; without this pass the first episode after loading would find them
    // still in creation order and differ from every later one with the same start in the last
    // bits (the robot scene: 1e-11 after 13 steps; OdeEpisodes test).
    collide();
  } catch (...) {
    release();
    throw;
  }
}

Simulator::~Simulator() { release(); }

void Simulator::release() {
  for (auto& o : objects_) {
    for (auto& g : o->geoms) {
      if (g->id) dGeomDestroy(g->id);
      if (g->heightfield) dGeomHeightfieldDataDestroy(g->heightfield);
      g->id = nullptr;
      g->heightfield = nullptr;
    }
    if (o->space) dSpaceDestroy(o->space);
    o->space = nullptr;
  }
  objects_.clear();
  if (contacts_) dJointGroupDestroy(contacts_);
  if (world_) dWorldDestroy(world_);  // also destroys bodies and joints
  contacts_ = nullptr;
  world_ = nullptr;
}

void Simulator::kd(double k, double d, double* erp, double* cfm) const {
  const double h = h_;
  if (!(h * k + d > 0)) throw Error("spring constant K and damping D give h*K + D <= 0");
  *erp = h * k / (h * k + d);
  *cfm = 1 / (h * k + d);
}

const Object* Simulator::object(const std::string& n) const {
  for (const auto& o : objects_)
    if (o->name == n) return o.get();
  return nullptr;
}

void Simulator::build_object(const XmlNode& node) {
  auto obj = std::make_unique<Object>();
  Object* o = obj.get();
  o->name = node.str("name");
  if (object(o->name)) throw node.error("object '" + o->name + "' defined twice");
  o->space = dHashSpaceCreate(nullptr);
  objects_.push_back(std::move(obj));
  // Read order: bodies, geoms, joints, initial conditions, forces, fixed point (facts 5).
  for (const XmlNode* b : node.all("body")) build_body(o, *b);
  for (const XmlNode* b : node.all("initialcondition")) {
    InitialCondition ic;
    const std::string bn = b->str("bodyname");
    ic.body = o->body(bn);
    if (!ic.body) throw b->error("no body '" + bn + "' in object '" + o->name + "'");
    ic.rotation = read_rotation(*b, nullptr, true);
    o->initial.push_back(std::move(ic));
  }
  if (const XmlNode* f = node.child("fixedpoint")) {
    o->fixed = std::make_unique<FixedPoint>();
    const std::string bn = f->str("bodyname");
    o->fixed->body = o->body(bn);
    if (!o->fixed->body) throw f->error("no body '" + bn + "' in object '" + o->name + "'");
    o->fixed->point = read_vec(*f, "bodyX", "bodyY", "bodyZ", 0, true);
    o->fixed->world[0].compile(f->str("worldX"), nullptr, true, *f);
    o->fixed->world[1].compile(f->str("worldY"), nullptr, true, *f);
    o->fixed->world[2].compile(f->str("worldZ"), nullptr, true, *f);
  }
  // Assemble at the initial condition, then create joints (this fixes their zero positions)
  // and geoms (their offsets are relative to the bodies).
  std::vector<const XmlNode*> joint_nodes;
  for (const XmlNode* j : node.all("joint"))
    if (describe_joint(o, *j)) joint_nodes.push_back(j);
  assemble(o, true, false);
  for (const XmlNode* g : node.all("geom")) build_geom(o, *g);
  for (size_t i = 0; i < joint_nodes.size(); ++i) create_joint(o->joints[i].get(), *joint_nodes[i]);
  for (const XmlNode* f : node.all("externalforce")) {
    ExternalForce ef;
    const std::string bn = f->str("bodyname");
    ef.body = o->body(bn);
    if (!ef.body) throw f->error("no body '" + bn + "' in object '" + o->name + "'");
    ef.force = read_vec(*f, "forceX", "forceY", "forceZ", 0, true);
    ef.point = read_vec(*f, "bodyX", "bodyY", "bodyZ", 0, true);
    o->forces.push_back(ef);
  }
  // Joints are now in place: re-assemble once more (joint creation does not move bodies, but
  // servo discs must start at the joints' positions).
  assemble(o, false, false);
}

void Simulator::build_body(Object* o, const XmlNode& n) {
  auto body = std::make_unique<Body>();
  body->name = n.str("name");
  body->object = o;
  if (o->body(body->name)) throw n.error("body '" + body->name + "' defined twice");
  if (body->name == "world") throw n.error("'world' is reserved for the fixed world");
  body->cm = read_vec(n, "CMX", "CMY", "CMZ", 0, false);
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, n.number("mass"), 0, 0, 0, n.number("IXX"), n.number("IYY"),
                     n.number("IZZ"), n.number("IXY", 0), n.number("IXZ", 0), n.number("IYZ", 0));
  if (!(m.mass > 0)) throw n.error("expected a positive mass");
  if (!dMassCheck(&m))
    throw n.error(
        "the inertia tensor is not positive definite (or violates the triangle "
        "inequality)");
  for (const XmlNode* a : n.all("anchor"))
    body->anchors[a->str("name")] = read_vec(*a, "x", "y", "z", 0, false);
  body->id = dBodyCreate(world_);
  dBodySetMass(body->id, &m);
  o->bodies.push_back(std::move(body));
}

void Simulator::build_geom(Object* o, const XmlNode& n) {
  auto geom = std::make_unique<Geom>();
  Geom* g = geom.get();
  g->name = n.str("name", "");
  g->object = o;
  g->material = n.integer("material");
  const std::string type = n.str("type");
  if (type == "sphere") {
    g->id = dCreateSphere(o->space, n.number("radius"));
  } else if (type == "box") {
    g->id = dCreateBox(o->space, n.number("dx"), n.number("dy"), n.number("dz"));
  } else if (type == "cylinder") {
    g->id = dCreateCylinder(o->space, n.number("radius"), n.number("length"));
  } else if (type == "capsule") {
    g->id = dCreateCapsule(o->space, n.number("radius"), n.number("length"));
  } else if (type == "plane") {
    g->id = dCreatePlane(o->space, n.number("A"), n.number("B"), n.number("C"), n.number("D"));
  } else if (type == "heightfield") {
    const int nx = n.integer("numx"), nz = n.integer("numz");
    const double dx = n.number("dx"), dz = n.number("dz");
    if (nx < 2 || nz < 2) throw n.error("a heightfield needs numx, numz >= 2");
    g->heights.resize(static_cast<size_t>(nx) * nz);
    if (n.has("heightfunc")) {
      mu::Parser p;
      double x = 0, z = 0;
      try {
        p.DefineVar("x", &x);
        p.DefineVar("z", &z);
        p.SetExpr(n.str("heightfunc"));
        for (int iz = 0; iz < nz; ++iz)
          for (int ix = 0; ix < nx; ++ix) {
            x = -dx / 2 + ix * dx / (nx - 1);
            z = -dz / 2 + iz * dz / (nz - 1);
            g->heights[static_cast<size_t>(iz) * nx + ix] = p.Eval();
          }
      } catch (const mu::Parser::exception_type& e) {
        throw n.child("heightfunc")->error("bad height function: " + e.GetMsg());
      }
    } else {
      const XmlNode& data = n.section("heightdata");
      size_t k = 0;
      auto put = [&](const std::string& s, const XmlNode& at) {
        double v;
        if (!parse_number(s, &v)) throw at.error("expected a height, found '" + s + "'");
        if (k >= g->heights.size()) throw at.error("more than numx*numz heights");
        g->heights[k++] = v;
      };
      for (const XmlNode& c : data.children) {
        if (c.name == "h") put(c.text, c);
        if (c.name == "hrow")
          for (const std::string& s : text::split(c.text, ';'))
            if (!text::trim(s).empty()) put(s, c);
      }
      if (k != g->heights.size())
        throw data.error("expected numx*numz = " + std::to_string(g->heights.size()) +
                         " heights, found " + std::to_string(k));
    }
    g->heightfield = dGeomHeightfieldDataCreate();
    dGeomHeightfieldDataBuildDouble(g->heightfield, g->heights.data(), 0, dx, dz, nx, nz, 1, 0, 0,
                                    n.boolean("wrap", false) ? 1 : 0);
    g->id = dCreateHeightfield(o->space, g->heightfield, 1);
  } else {
    throw n.error("unknown geom type '" + type +
                  "' (expected sphere, box, cylinder, capsule, plane or heightfield)");
  }
  dGeomSetData(g->id, g);
  if (type != "plane") {
    const Vec3 pos = read_vec(n, "x", "y", "z", 0, true);
    RotationSpec rot = read_rotation(n, nullptr, false);
    dMatrix3 r;
    to_ode(rot.evaluate(nullptr), r);
    if (n.has("bodyname")) {
      Body* b = o->body(n.str("bodyname"));
      if (!b) throw n.error("no body '" + n.str("bodyname") + "' in object '" + o->name + "'");
      dGeomSetBody(g->id, b->id);
      const Vec3 off = pos - b->cm;
      dGeomSetOffsetPosition(g->id, off.x(), off.y(), off.z());
      dGeomSetOffsetRotation(g->id, r);
    } else {
      dGeomSetPosition(g->id, pos.x(), pos.y(), pos.z());
      dGeomSetRotation(g->id, r);
    }
  }
  o->geoms.push_back(std::move(geom));
}

Body* Simulator::lookup_body(Object* o, const XmlNode& anchor, Vec3* point) const {
  const std::string bn = anchor.str("bodyname");
  const std::string an = anchor.str("anchorname");
  if (bn == "world") {
    auto it = world_anchors_.find(an);
    if (it == world_anchors_.end()) throw anchor.error("no world anchor '" + an + "'");
    *point = it->second;
    return nullptr;
  }
  Body* b = o->body(bn);
  if (!b) throw anchor.error("no body '" + bn + "' in object '" + o->name + "'");
  auto it = b->anchors.find(an);
  if (it == b->anchors.end()) throw anchor.error("body '" + bn + "' has no anchor '" + an + "'");
  *point = it->second;
  return b;
}

bool Simulator::describe_joint(Object* o, const XmlNode& n) {
  const std::string type = n.str("type");
  auto joint = std::make_unique<Joint>();
  Joint* j = joint.get();
  j->name = n.str("name");
  j->object = o;
  if (o->joint(j->name)) throw n.error("joint '" + j->name + "' defined twice");
  if (type == "hinge") {
    j->type = Joint::kHinge;
  } else if (type == "slider") {
    j->type = Joint::kSlider;
  } else if (type == "ball") {
    j->type = Joint::kBall;
  } else if (type == "universal") {
    j->type = Joint::kUniversal;
  } else if (type == "fixed") {
    j->type = Joint::kFixed;
  } else {
    log::warning(n.file, "line " + std::to_string(n.line) + ": joint type '" + type +
                             "' is not supported; joint '" + j->name + "' ignored");
    return false;
  }
  Vec3 p1, p2;
  const XmlNode& a1 = n.section("anchor1");
  const XmlNode& a2 = n.section("anchor2");
  j->body1 = lookup_body(o, a1, &p1);
  j->body2 = lookup_body(o, a2, &p2);
  j->anchor1 = a1.str("anchorname");
  j->anchor2 = a2.str("anchorname");
  if (!j->body1 && !j->body2) throw n.error("a joint needs at least one body besides the world");
  o->joints.push_back(std::move(joint));
  return true;
}

void Simulator::create_joint(Joint* j, const XmlNode& n) {
  const Vec3 anchor = j->body1 ? j->body1->world_point(j->body1->anchors.at(j->anchor1))
                               : world_anchors_.at(j->anchor1);
  auto axis = [&](const char* x, const char* y, const char* z) {
    return Vec3(n.number(x), n.number(y), n.number(z));
  };
  switch (j->type) {
    case Joint::kHinge:
      j->id = dJointCreateHinge(world_, nullptr);
      break;
    case Joint::kSlider:
      j->id = dJointCreateSlider(world_, nullptr);
      break;
    case Joint::kBall:
      j->id = dJointCreateBall(world_, nullptr);
      break;
    case Joint::kUniversal:
      j->id = dJointCreateUniversal(world_, nullptr);
      break;
    case Joint::kFixed:
      j->id = dJointCreateFixed(world_, nullptr);
      break;
  }
  dJointAttach(j->id, j->body1 ? j->body1->id : nullptr, j->body2 ? j->body2->id : nullptr);
  auto set_param = [j](int param, double value) {
    if (j->type == Joint::kHinge) dJointSetHingeParam(j->id, param, value);
    if (j->type == Joint::kSlider) dJointSetSliderParam(j->id, param, value);
  };
  switch (j->type) {
    case Joint::kHinge: {
      dJointSetHingeAnchor(j->id, anchor.x(), anchor.y(), anchor.z());
      const Vec3 ax = axis("axisX", "axisY", "axisZ");
      dJointSetHingeAxis(j->id, ax.x(), ax.y(), ax.z());
      break;
    }
    case Joint::kSlider: {
      const Vec3 ax = axis("axisX", "axisY", "axisZ");
      dJointSetSliderAxis(j->id, ax.x(), ax.y(), ax.z());
      break;
    }
    case Joint::kBall:
      dJointSetBallAnchor(j->id, anchor.x(), anchor.y(), anchor.z());
      break;
    case Joint::kUniversal: {
      dJointSetUniversalAnchor(j->id, anchor.x(), anchor.y(), anchor.z());
      const Vec3 ax1 = axis("axis1X", "axis1Y", "axis1Z");
      const Vec3 ax2 = axis("axis2X", "axis2Y", "axis2Z");
      dJointSetUniversalAxis1(j->id, ax1.x(), ax1.y(), ax1.z());
      dJointSetUniversalAxis2(j->id, ax2.x(), ax2.y(), ax2.z());
      break;
    }
    case Joint::kFixed:
      dJointSetFixed(j->id);
      break;
  }
  if (j->type == Joint::kHinge || j->type == Joint::kSlider) {
    const double lo = n.number("lowerlimit", -dInfinity), hi = n.number("upperlimit", dInfinity);
    if (lo > hi) throw n.error("lowerlimit is above upperlimit");
    set_param(dParamLoStop, lo);
    set_param(dParamHiStop, hi);
    set_param(dParamLoStop, lo);  // ODE ignores a low stop above the current high stop
    if (n.has("stopK")) {
      double erp, cfm;
      kd(n.number("stopK"), n.number("stopD"), &erp, &cfm);
      set_param(dParamStopERP, erp);
      set_param(dParamStopCFM, cfm);
    } else {
      if (n.has("stopERP")) set_param(dParamStopERP, n.number("stopERP"));
      if (n.has("stopCFM")) set_param(dParamStopCFM, n.number("stopCFM"));
    }
    j->dry_friction = n.number("dryfriction", 0);
    if (j->dry_friction > 0) {
      set_param(dParamVel, 0);
      set_param(dParamFMax, j->dry_friction);
    }
    for (const XmlNode* mn : n.all("motor")) {
      Motor m;
      const std::string mt = mn->str("type");
      m.axis = mn->integer("axis", 0);
      if (m.axis != 0) throw mn->error("hinge and slider motors have only axis 0");
      if (mt == "torque" || mt == "force") {
        m.type = mt == "torque" ? Motor::kTorque : Motor::kForce;
        m.damping = mn->number("lineardamping", 0);
      } else if (mt == "servo" || mt == "dynamixel") {
        m.type = Motor::kServo;
        m.k = mn->number("torqueconstant");
        m.resistance = mn->number("terminalresistance");
        m.ratio = mn->number("gearboxratio");
        m.efficiency = mn->number("gearboxefficiency");
        m.supply = mn->number("supplyvoltage");
        m.armature = mn->number("armatureinertia", 0);
        if (!(m.resistance > 0)) throw mn->error("expected a positive terminalresistance");
        if (!(m.k * m.ratio != 0))
          throw mn->error("expected nonzero torqueconstant and gearbox ratio");
        if (m.armature * m.ratio * m.ratio > 0) {
          m.tracker_k = mn->number("trackerK");
          m.tracker_d = mn->number("trackerD");
        }
      } else {
        throw mn->error("unknown motor type '" + mt +
                        "' (expected torque, force, servo or dynamixel)");
      }
      for (const Motor& other : j->motors)
        if (other.axis == m.axis) throw mn->error("two motors on the same axis");
      j->motors.push_back(m);
    }
  } else if (n.has("motor")) {
    throw n.child("motor")->error("motors are supported on hinge and slider joints only");
  }
}

void Simulator::build_collisions(const XmlNode& n) {
  for (const XmlNode* c : n.all("contact")) {
    Surface s;
    s.m1 = c->integer("material1");
    s.m2 = c->integer("material2");
    dSurfaceParameters& p = s.params;
    std::memset(&p, 0, sizeof p);
    p.mode = 0;
    const double mu = c->number("mu", 0);
    p.mu = mu < 0 ? dInfinity : mu;
    if (c->has("K")) {
      kd(c->number("K"), c->number("D"), &p.soft_erp, &p.soft_cfm);
      p.mode |= dContactSoftERP | dContactSoftCFM;
    } else if (c->has("ERP")) {
      p.soft_erp = c->number("ERP");
      p.soft_cfm = c->number("CFM");
      p.mode |= dContactSoftERP | dContactSoftCFM;
    }
    if (c->has("bounce")) {
      p.mode |= dContactBounce;
      p.bounce = c->number("bounce");
      p.bounce_vel = c->number("bouncevel", 0);
    }
    if (c->has("slip")) {
      p.mode |= dContactSlip1 | dContactSlip2;
      p.slip1 = p.slip2 = c->number("slip");
    }
    if (c->integer("approximation", 0) == 1) p.mode |= dContactApprox1;
    surfaces_.push_back(s);
  }
  for (const XmlNode* c : n.all("collision")) {
    const Object* o1 = object(c->str("object1"));
    const Object* o2 = object(c->str("object2"));
    if (!o1) throw c->error("no object '" + c->str("object1") + "'");
    if (!o2) throw c->error("no object '" + c->str("object2") + "'");
    collide_pairs_.emplace_back(o1->space, o2->space);
  }
}

void Simulator::assemble(Object* o, bool redraw, bool perturb) {
  // 1. Rotations from the initial conditions (re-drawn when asked), centres of mass at the
  //    origin, velocities zero.
  if (redraw) {
    std::map<std::string, double> extra;
    if (perturb && has_leo_body(*o)) extra = leo_perturbation(rng_);
    for (InitialCondition& ic : o->initial) {
      double angle = 0;
      if (auto it = extra.find(ic.body->name); it != extra.end()) angle = it->second;
      ic.body->rotation = ic.rotation.evaluate(rng_, &angle);
    }
  }
  for (const auto& b : o->bodies) {
    dMatrix3 r;
    to_ode(b->rotation, r);
    dBodySetRotation(b->id, r);
    dBodySetPosition(b->id, 0, 0, 0);
    dBodySetLinearVel(b->id, 0, 0, 0);
    dBodySetAngularVel(b->id, 0, 0, 0);
    dBodySetForce(b->id, 0, 0, 0);
    dBodySetTorque(b->id, 0, 0, 0);
  }
  // 2. Joints in file order pull the second body's group onto the first anchor.
  std::map<const Body*, int> group;
  for (size_t i = 0; i < o->bodies.size(); ++i) group[o->bodies[i].get()] = static_cast<int>(i);
  auto move_group = [&](int g, const Vec3& d) {
    for (const auto& b : o->bodies) {
      if (group[b.get()] != g) continue;
      const dReal* p = dBodyGetPosition(b->id);
      dBodySetPosition(b->id, p[0] + d.x(), p[1] + d.y(), p[2] + d.z());
    }
  };
  auto merge = [&](int from, int to) {
    for (auto& [b, g] : group)
      if (g == from) g = to;
  };
  for (const auto& j : o->joints) {
    auto anchor_world = [&](Body* b, const std::string& name) -> Vec3 {
      if (!b) return world_anchors_.at(name);
      return b->world_point(b->anchors.at(name));
    };
    const Vec3 p1 = anchor_world(j->body1, j->anchor1);
    const Vec3 p2 = anchor_world(j->body2, j->anchor2);
    if (j->body2) {
      const int g2 = group[j->body2];
      if (j->body1 && group[j->body1] == g2) continue;  // closed loop: already placed
      move_group(g2, p1 - p2);
      if (j->body1) merge(g2, group[j->body1]);
    } else if (j->body1) {
      move_group(group[j->body1], p2 - p1);
    }
  }
  // 3. The fixed point moves the whole object.
  if (o->fixed) {
    FixedPoint& f = *o->fixed;
    if (redraw)
      for (int k = 0; k < 3; ++k) f.target[k] = f.world[k].eval(rng_->uniform());
    const Vec3 d = f.target - f.body->world_point(f.point);
    for (const auto& b : o->bodies) {
      const dReal* p = dBodyGetPosition(b->id);
      dBodySetPosition(b->id, p[0] + d.x(), p[1] + d.y(), p[2] + d.z());
    }
  }
  // 4. Servo discs start at the joints' positions.
  for (const auto& j : o->joints)
    for (Motor& m : j->motors) {
      if (!j->id) continue;
      m.disc_angle = j->position();
      m.disc_rate = j->rate();
    }
  moved_ = true;
}

void Simulator::reset(bool randomize) {
  init_ode();
  for (auto& o : objects_) assemble(o.get(), randomize, randomize);
  zero_commands();
  ode_message.clear();
}

void Simulator::zero_commands() {
  for (Actuator& a : actuators_) command(&a, 0);
  for (auto& o : objects_)
    for (auto& j : o->joints)
      for (Motor& m : j->motors) m.torque = m.voltage = 0;
}

void Simulator::command(Actuator* a, double value) {
  a->command = value;
  if (a->mode == Actuator::kAnchorForce || a->motor == nullptr) return;
  Motor& m = *a->motor;
  if (a->mode == Actuator::kVoltage) {
    if (m.type == Motor::kServo) m.voltage = value;
  } else if (m.type == Motor::kServo) {
    // A torque command to a DC motor becomes the voltage that gives it at the current speed.
    const double gk = m.ratio * m.k;
    m.torque = value;
    m.voltage = value * m.resistance / gk + gk * a->joint->rate();
  } else {
    m.torque = value;
  }
}

void Simulator::apply_actuation(double h) {
  for (auto& o : objects_) {
    for (auto& j : o->joints) {
      for (Motor& m : j->motors) {
        const double w = j->rate();
        double effort;
        if (m.type == Motor::kServo) {
          const double gk = m.ratio * m.k;
          const double v = std::clamp(m.voltage, -m.supply, m.supply);
          effort = gk * (v - gk * w) / m.resistance;
          const double inertia = m.armature * m.ratio * m.ratio;
          if (inertia > 0) {
            const double tc =
                m.tracker_k * (j->position() - m.disc_angle) + m.tracker_d * (w - m.disc_rate);
            m.disc_rate += h * tc / inertia;
            m.disc_angle += h * m.disc_rate;
            effort -= tc;
          }
          effort *= m.efficiency;
        } else {
          effort = m.torque - m.damping * w;
        }
        j->add_effort(effort);
      }
    }
    for (const ExternalForce& f : o->forces) {
      const Vec3 p = f.point - f.body->cm;
      dBodyAddForceAtRelPos(f.body->id, f.force.x(), f.force.y(), f.force.z(), p.x(), p.y(), p.z());
    }
  }
  for (const Actuator& a : actuators_) {
    if (a.mode != Actuator::kAnchorForce) continue;
    const Vec3 f = a.direction * a.command;
    const Vec3 p = a.point - a.body->cm;
    dBodyAddForceAtRelPos(a.body->id, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
  }
}

void Simulator::near_callback(void* data, dGeomID a, dGeomID b) {
  Simulator* sim = static_cast<Simulator*>(data);
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (ba && ba == bb) return;
  if (!ba && !bb) return;  // two static geoms
  const int n = dCollide(a, b, static_cast<int>(sim->contact_buffer_.size()),
                         &sim->contact_buffer_[0].geom, sizeof(dContact));
  if (n <= 0) return;
  Geom* ga = static_cast<Geom*>(dGeomGetData(a));
  Geom* gb = static_cast<Geom*>(dGeomGetData(b));
  ga->contact = gb->contact = true;
  dSurfaceParameters surface;
  std::memset(&surface, 0, sizeof surface);
  for (const Surface& s : sim->surfaces_) {
    if ((s.m1 == ga->material && s.m2 == gb->material) ||
        (s.m1 == gb->material && s.m2 == ga->material)) {
      surface = s.params;
      break;
    }
  }
  for (int i = 0; i < n; ++i) {
    dContact& c = sim->contact_buffer_[static_cast<size_t>(i)];
    c.surface = surface;
    dJointID cj = dJointCreateContact(sim->world_, sim->contacts_, &c);
    dJointAttach(cj, ba, bb);
  }
}

void Simulator::collide() {
  dJointGroupEmpty(contacts_);
  for (auto& o : objects_)
    for (auto& g : o->geoms) g->contact = false;
  for (const auto& [s1, s2] : collide_pairs_) {
    if (s1 == s2) {
      dSpaceCollide(s1, this, &Simulator::near_callback);
    } else {
      dSpaceCollide2(reinterpret_cast<dGeomID>(s1), reinterpret_cast<dGeomID>(s2), this,
                     &Simulator::near_callback);
    }
  }
}

void Simulator::substeps(int n, double h) {
  for (int i = 0; i < n; ++i) {
    if (moved_) {
      collide();
      moved_ = false;
    }
    apply_actuation(h);
    if (!dWorldStep(world_, h)) throw Error("ODE could not allocate memory for a world step");
    if (!ode_message.empty()) {
      std::string m;
      m.swap(ode_message);
      throw Error(m);
    }
    collide();
  }
}

void Simulator::control_step() {
  if (delay_ > 0) {
    substeps(rest_steps_, rest_h_);
    snapshot();
    substeps(delay_steps_, delay_h_);
  } else {
    substeps(substeps_, h_);
    snapshot();
  }
  clock_ += step_time_;
}

void Simulator::snapshot() {
  for (Sensor* s : sensor_list_) s->value = s->read();
}

void Simulator::check_finite(const std::string& path) const {
  for (const auto& o : objects_)
    for (const auto& b : o->bodies) {
      const dReal* p = dBodyGetPosition(b->id);
      const dReal* v = dBodyGetLinearVel(b->id);
      const dReal* w = dBodyGetAngularVel(b->id);
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k]))
          throw NumericError(
              path, "body " + o->name + "." + b->name + " has a non-finite position or velocity");
    }
}

// --- Sensors and actuators (facts 7.2, 7.3) ---------------------------------------------------

std::function<double()> Simulator::make_sensor(const std::string& name) {
  const size_t at = name.find('@');
  if (at != std::string::npos) {
    const auto left = text::split(name.substr(0, at), '.');
    const auto right = text::split(name.substr(at + 1), '.');
    if (left.size() != 3 || right.size() != 2) return nullptr;
    const Object* o1 = object(left[0]);
    const Object* o2 = object(right[0]);
    if (!o1 || !o2) return nullptr;
    const Body* b1 = o1->body(left[1]);
    const Body* b2 = o2->body(right[1]);
    if (!b1 || !b2) return nullptr;
    auto rel = [b1, b2]() -> Vec3 {
      const Vec3 d = to_eigen3(dBodyGetPosition(b1->id)) - to_eigen3(dBodyGetPosition(b2->id));
      return to_eigen(dBodyGetRotation(b2->id)).transpose() * d;
    };
    const std::string& q = left[2];
    if (q == "x") return [rel] { return rel().x(); };
    if (q == "y") return [rel] { return rel().y(); };
    if (q == "z") return [rel] { return rel().z(); };
    if (q == "azimuth")
      return [rel] {
        const Vec3 r = rel();
        return std::atan2(r.y(), r.x());
      };
    if (q == "elevation")
      return [rel] {
        const Vec3 r = rel();
        return std::atan2(r.z(), std::sqrt(r.x() * r.x() + r.y() * r.y()));
      };
    if (q == "distance") return [rel] { return rel().norm(); };
    return nullptr;
  }
  const auto parts = text::split(name, '.');
  if (parts.size() < 3) return nullptr;
  const Object* o = object(parts[0]);
  if (!o) return nullptr;
  std::string q = parts[2];
  for (size_t i = 3; i < parts.size(); ++i) q += "." + parts[i];
  if (const Joint* j = o->joint(parts[1])) {
    const Motor* m = j->motors.empty() ? nullptr : &j->motors.front();
    if (q == "angle" || q == "position") return [j] { return j->position(); };
    if (q == "anglerate" || q == "positionrate") return [j] { return j->rate(); };
    if (q == "torque") return [m] { return m && m->type != Motor::kServo ? m->torque : 0.0; };
    if (q == "voltage") return [m] { return m && m->type == Motor::kServo ? m->voltage : 0.0; };
    return nullptr;
  }
  if (const Body* b = o->body(parts[1])) {
    dBodyID id = b->id;
    int k = -1;
    if (q == "x" || q == "position.x") k = 0;
    if (q == "y" || q == "position.y") k = 1;
    if (q == "z" || q == "position.z") k = 2;
    if (k >= 0) return [id, k] { return dBodyGetPosition(id)[k]; };
    if (q == "velocity.x") return [id] { return dBodyGetLinearVel(id)[0]; };
    if (q == "velocity.y") return [id] { return dBodyGetLinearVel(id)[1]; };
    if (q == "velocity.z") return [id] { return dBodyGetLinearVel(id)[2]; };
    // ODE stores quaternions as (w, x, y, z).
    if (q == "orientation.w") return [id] { return dBodyGetQuaternion(id)[0]; };
    if (q == "orientation.x") return [id] { return dBodyGetQuaternion(id)[1]; };
    if (q == "orientation.y") return [id] { return dBodyGetQuaternion(id)[2]; };
    if (q == "orientation.z") return [id] { return dBodyGetQuaternion(id)[3]; };
    return nullptr;
  }
  if (const Geom* g = o->geom(parts[1])) {
    if (q == "contact") return [g] { return g->contact ? 1.0 : 0.0; };
  }
  return nullptr;
}

const double* Simulator::sensor(const std::string& name) {
  if (auto it = sensors_.find(name); it != sensors_.end()) return &it->second->value;
  std::function<double()> read = make_sensor(name);
  if (!read) return nullptr;
  auto s = std::make_unique<Sensor>();
  s->read = std::move(read);
  s->value = s->read();
  const double* p = &s->value;
  sensor_list_.push_back(s.get());
  sensors_[name] = std::move(s);
  return p;
}

Actuator* Simulator::actuator(const std::string& name, const XmlNode& where) {
  if (auto it = actuator_names_.find(name); it != actuator_names_.end()) return it->second;
  const auto parts = text::split(name, '.');
  auto fail = [&](const std::string& why) -> Actuator* {
    throw where.error("cannot use actuator '" + name + "': " + why);
  };
  if (parts.size() < 3) return fail("expected object.joint.mode or object.body.anchor.axis");
  Object* o = nullptr;
  for (auto& obj : objects_)
    if (obj->name == parts[0]) o = obj.get();
  if (!o) return fail("no object '" + parts[0] + "'");
  Actuator a;
  if (Joint* j = o->joint(parts[1])) {
    int axis = 0;
    std::string mode = parts[2];
    if (parts.size() == 4 && (parts[2] == "axis2" || parts[2] == "axis3")) {
      axis = parts[2] == "axis2" ? 1 : 2;
      mode = parts[3];
    } else if (parts.size() != 3) {
      return fail("expected object.joint.mode");
    }
    if (mode == "torque")
      a.mode = Actuator::kTorque;
    else if (mode == "force")
      a.mode = Actuator::kForce;
    else if (mode == "voltage")
      a.mode = Actuator::kVoltage;
    else
      return fail("unknown mode '" + mode + "' (expected torque, force or voltage)");
    for (Motor& m : j->motors)
      if (m.axis == axis) a.motor = &m;
    if (!a.motor) return fail("joint '" + parts[1] + "' has no motor on that axis");
    a.joint = j;
  } else if (Body* b = o->body(parts[1])) {
    if (parts.size() != 4) return fail("expected object.body.anchor.x|y|z");
    auto it = b->anchors.find(parts[2]);
    if (it == b->anchors.end())
      return fail("body '" + parts[1] + "' has no anchor '" + parts[2] + "'");
    a.mode = Actuator::kAnchorForce;
    a.body = b;
    a.point = it->second;
    if (parts[3] == "x")
      a.direction = Vec3::UnitX();
    else if (parts[3] == "y")
      a.direction = Vec3::UnitY();
    else if (parts[3] == "z")
      a.direction = Vec3::UnitZ();
    else
      return fail("expected axis x, y or z");
  } else {
    return fail("no joint or body '" + parts[1] + "' in object '" + parts[0] + "'");
  }
  actuators_.push_back(a);
  actuator_names_[name] = &actuators_.back();
  return &actuators_.back();
}

}  // namespace grl::ode
