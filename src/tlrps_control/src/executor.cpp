#include "tlrps_control/executor.h"

#include <algorithm>
#include <set>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace tlrps_control
{
namespace
{
const double DEG = M_PI / 180.0;

std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string at(double x, double y)
{
  return "(" + num(x) + ", " + num(y) + ")";
}

double yawOf(const Eigen::Isometry3d& t)
{
  return std::atan2(t.linear()(1, 0), t.linear()(0, 0)) / DEG;
}

Eigen::Isometry3d baseOf(const workcell_description::Workcell& wc)
{
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translation() = Eigen::Vector3d(wc.base_x, wc.base_y, 0.0);
  b.linear() = Eigen::AngleAxisd(wc.base_theta * DEG, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return b;
}
}  // namespace

std::string verbName(int verb)
{
  switch (verb)
  {
    case TaskCommand::PUT_IN:
      return "put-in";
    case TaskCommand::PUT_AT:
      return "put-at";
    case TaskCommand::PUT_DOWN:
      return "put-down";
  }
  return "verb " + std::to_string(verb);
}

std::string outcomeName(int outcome)
{
  static const char* names[] = { "DONE", "FAILED_GRASP", "COLLISION", "UNREACHABLE_OBJECT", "UNREACHABLE_LOCATION",
                                 "REJECTED" };
  return outcome >= 0 && outcome <= 5 ? names[outcome] : "outcome " + std::to_string(outcome);
}

Executor::Executor(const ArmModel& arm, const workcell_description::ComponentTypes& types,
                   const workcell_description::Workcell& workcell, WorldModel& model, const ExecutorParams& params)
  : arm_(arm)
  , types_(types)
  , workcell_(workcell)
  , model_(model)
  , params_(params)
  , ik_(arm, baseOf(workcell))
  , world_(arm, types, workcell, -params.safety_margin, params.check_step)
  , pick_place_(arm, ik_, types, workcell, world_, params.pick_place)
  , planner_(world_, arm, params.planner, &ik_)
{
  if (params_.home.size() != 3)
    throw std::runtime_error("executor: home must be [x, y, z]");
  if (!params_.camera.empty() && params_.camera.size() != 3)
    throw std::runtime_error("executor: camera must be [x, y, z] or empty");
  for (const auto& kv : types_)
  {
    tallest_ = std::max(tallest_, kv.second.height());
    widest_ = std::max(widest_, kv.second.footprint());
  }
  const IkResult r = ik_.topDown(params_.home[0], params_.home[1], params_.home[2], params_.home_opening_deg,
                                 arm.finger().upper);
  if (!r.ok)
    throw std::runtime_error("executor: the home pose " + at(params_.home[0], params_.home[1]) + " is out of reach: " +
                             r.why);
  home_ = r.state;
  Contact c;
  if (!world_.valid(home_, &c))
    throw std::runtime_error("executor: the home pose collides: " + c.link + " with " + c.object);
  std::string why;
  if (!setMode(params_.mode, &why))
    throw std::runtime_error("executor: " + why);
  if (params_.recovery != "return" && params_.recovery != "hold")
    throw std::runtime_error("executor: recovery must be return or hold, not '" + params_.recovery + "'");
}

bool Executor::setMode(const std::string& mode, std::string* detail)
{
  if (mode != "csr" && mode != "user")
  {
    *detail = "unknown control mode '" + mode + "': use csr or user";
    return false;
  }
  if (busy() && mode != mode_)
  {
    *detail = "busy with command " + std::to_string(cmd_.id) + ": the mode changes once it is reported";
    return false;
  }
  mode_ = mode;
  *detail = "TLRPS takes commands from " + mode;
  return true;
}

bool Executor::adoptHand(const Hand& h, std::string* why)
{
  if (busy())
  {
    *why = "busy";
    return false;
  }
  const WorldObject* o = model_.find(h.held);
  if (!o || !types_.count(o->type))
  {
    *why = "'" + h.held + "' is not an object of the world model";
    return false;
  }
  held_ = h.held;
  type_ = o->type;
  in_hand_ = h.in_hand;
  held_width_ = h.width;
  finger_ = h.width / 2.0;
  // the collision world takes in only objects not held: in first, then held and carried by the hand
  model_.setHeld("");
  syncWorld();
  model_.setHeld(held_);
  syncWorld();
  world_.attach(held_, in_hand_);
  return true;
}

bool Executor::adoptGrasp(const std::string& id, const ArmState& s, std::string* why)
{
  if (busy())
  {
    *why = "busy";
    return false;
  }
  const WorldObject* o = model_.find(id);
  const auto ty = o ? types_.find(o->type) : types_.end();
  if (!o || ty == types_.end() || o->held)
  {
    *why = "'" + id + "' is not an object of the world model on the table";
    return false;
  }
  syncWorld();
  Eigen::Isometry3d obj;
  if (!world_.scene().objectPose(id, &obj))
  {
    *why = "'" + id + "' is not in the collision world";
    return false;
  }
  const Eigen::Vector3d off = obj.translation() - ik_.tool(s).translation();
  if (off.head<2>().norm() > ty->second.footprint() || std::abs(off.z()) > ty->second.height())
  {
    *why = id + " is " + num(off.head<2>().norm()) + " m across and " + num(off.z()) +
           " m up from the tool point: not between the fingers";
    return false;
  }
  const Eigen::Isometry3d hand = world_.scene().linkPoses(s).at(pick_place_.handLink());
  return adoptHand(Hand{ id, hand.inverse() * obj, 2.0 * s.finger }, why);
}

std::vector<Occluder> Executor::occluders(const ArmState& s) const
{
  std::vector<Occluder> occ;
  // a disc of the arm (or of what it holds) at p hides the table below it and, seen by the camera,
  // its shadow along the camera's rays on the tabletop and on the tallest objects' tops
  auto disc = [&](const Eigen::Vector3d& p, double r) {
    occ.push_back(Occluder{ p.x(), p.y(), r });
    if (params_.camera.size() != 3 || p.z() >= params_.camera[2] - 0.01)
      return;
    const Eigen::Vector3d cam(params_.camera[0], params_.camera[1], params_.camera[2]);
    for (const double top : { 0.0, 0.5 * tallest_, tallest_ })
    {
      const double k = (cam.z() - top) / (cam.z() - p.z());
      if (k > 1.0)  // else it is below that height: it hides nothing there but what is under it
        occ.push_back(Occluder{ cam.x() + (p.x() - cam.x()) * k, cam.y() + (p.y() - cam.y()) * k, r * k });
    }
  };
  // each link's collision shape as a row of discs along its longest side: a long forearm hides a strip
  // of the table, not a disc as wide as it is long
  const LinkPoses poses = world_.scene().linkPoses(s);
  for (const auto& ls : arm_.shapes())
  {
    const Eigen::Isometry3d t = poses.at(ls.link) * ls.origin;
    Eigen::Vector3d size = ls.type == LinkShape::BOX ? ls.size : Eigen::Vector3d(2 * ls.size.x(), 2 * ls.size.x(), ls.size.y());
    int axis = 0;
    size.maxCoeff(&axis);
    const double length = size[axis];
    double cross = 0.0;
    for (int k = 0; k < 3; ++k)
      if (k != axis)
        cross = std::max(cross, size[k]);
    const double r = 0.5 * cross + 0.008;
    const int n = std::max(1, static_cast<int>(std::ceil(length / r)));
    const Eigen::Vector3d dir = t.linear().col(axis);
    for (int k = 0; k < n; ++k)
      disc(t.translation() + dir * (-0.5 * length + (k + 0.5) * length / n), std::max(r, 0.5 * length / n + 0.004));
  }
  // the object in the hand, carried along: seen from above beside the fingers, it is no new object
  if (!held_.empty() && types_.count(type_))
    disc((poses.at(pick_place_.handLink()) * in_hand_).translation(), types_.at(type_).footprint() / 2.0 + 0.01);
  return occ;
}

TaskReport Executor::reject(const TaskCommand& cmd, const std::string& detail, TaskReport::Rejection why) const
{
  TaskReport r;
  r.command_id = cmd.id;
  r.source = cmd.source;
  r.outcome = TaskReport::REJECTED;
  r.rejection = why;
  r.held = held_;
  r.object = cmd.object;
  r.x = cmd.x;
  r.y = cmd.y;
  r.detail = detail;
  return r;
}

TaskReport Executor::result(TaskReport::Outcome outcome, const std::string& detail) const
{
  TaskReport r;
  r.held = held_;
  r.command_id = cmd_.id;
  r.source = cmd_.source;
  r.outcome = outcome;
  r.object = cmd_.object;
  r.x = place_x_;
  r.y = place_y_;
  r.detail = detail;
  return r;
}

bool Executor::validate(const TaskCommand& cmd, TaskReport* report) const
{
  auto no = [&](const std::string& d, TaskReport::Rejection why = TaskReport::WRONG) {
    *report = reject(cmd, d, why);
    return false;
  };
  if (busy() && homing_ && (queued_ || params_.home_idle <= 0.0))
    return no(queued_ ? "busy: the arm is on its way to the home pose and command " + std::to_string(queued_->id) +
                            " waits for it; send the next after its report" :
                        "busy: the arm is on its way to the home pose; send the command once it is there",
              TaskReport::BUSY);
  if (busy() && !homing_)
    return no("busy with command " + std::to_string(cmd_.id) + " (" + verbName(cmd_.verb) + " " + cmd_.object +
                  "): send the next command after its report",
              TaskReport::BUSY);
  if (cmd.source != mode_)
    return no("TLRPS is under " + mode_ + " control and refuses commands from '" + cmd.source +
                  "' (switch with /tlrps/set_control)",
              TaskReport::NOT_IN_CONTROL);
  if (cmd.verb != TaskCommand::PUT_IN && cmd.verb != TaskCommand::PUT_AT && cmd.verb != TaskCommand::PUT_DOWN)
    return no("unknown verb " + std::to_string(cmd.verb) + ": use PUT_IN (0), PUT_AT (1) or PUT_DOWN (2)");
  if (cmd.verb == TaskCommand::PUT_DOWN)
  {
    if (held_.empty())
      return no("put-down with nothing held: use put-at to move an object");
    if (!cmd.object.empty() && cmd.object != held_)
      return no("put-down of " + cmd.object + ", but the hand holds " + held_);
  }
  else
  {
    const WorldObject* o = model_.find(cmd.object);
    if (cmd.object.empty())
      return no(verbName(cmd.verb) + " names no object");
    if (!o)
      return no("unknown object '" + cmd.object + "': the world model has no such object");
    if (!held_.empty() && cmd.object != held_)
      return no("the hand holds " + held_ + ": put it down (put-down) before moving " + cmd.object);
  }
  const std::string obj = cmd.verb == TaskCommand::PUT_DOWN ? held_ : cmd.object;
  const WorldObject* o = model_.find(obj);
  if (cmd.verb == TaskCommand::PUT_IN)
  {
    const auto* cpt = workcell_.compartment(cmd.compartment);
    if (!cpt)
      return no("unknown compartment '" + cmd.compartment + "': the workcell has compartment-1-1 to compartment-" +
                std::to_string(workcell_.rows) + "-" + std::to_string(workcell_.cols));
    if (o && !cpt->acceptsType(o->type))
      return no(cmd.compartment + " does not accept " + o->type + " (" + obj + ")");
    for (const auto& kv : model_.objects())
    {
      if (kv.first == obj || kv.second.held)
        continue;
      if (workcell_.compartmentAt(kv.second.x, kv.second.y) == cpt)
        return no(cmd.compartment + " is occupied by " + kv.first);
    }
  }
  else
  {
    if (!std::isfinite(cmd.x) || !std::isfinite(cmd.y))
      return no(verbName(cmd.verb) + ": the coordinates (" + std::to_string(cmd.x) + ", " + std::to_string(cmd.y) +
                ") are not finite");
    if (!workcell_.onTable(cmd.x, cmd.y))
      return no(verbName(cmd.verb) + ": " + at(cmd.x, cmd.y) + " is off the table (x " + num(workcell_.table.x - workcell_.table.size_x / 2) +
                " to " + num(workcell_.table.x + workcell_.table.size_x / 2) + ", y " +
                num(workcell_.table.y - workcell_.table.size_y / 2) + " to " +
                num(workcell_.table.y + workcell_.table.size_y / 2) + ")");
    if (o && workcell_.inBin(cmd.x, cmd.y, types_.at(o->type).footprint() / 2.0))
      return no(verbName(cmd.verb) + ": " + at(cmd.x, cmd.y) + " is over the bin: use put-in with a compartment");
  }
  return true;
}

bool Executor::hidesTarget(const TaskCommand& cmd, const ArmState& s) const
{
  std::vector<std::pair<double, double>> at;  // the object to take (unless in the hand) and where it goes
  if (held_.empty())
    if (const WorldObject* o = model_.find(cmd.object))
      at.emplace_back(o->x, o->y);
  if (cmd.verb == TaskCommand::PUT_IN)
  {
    if (const auto* cpt = workcell_.compartment(cmd.compartment))
      at.emplace_back(cpt->x, cpt->y);
  }
  else
    at.emplace_back(cmd.x, cmd.y);  // put-at, and put-down of what the hand holds
  // as far out as a part reaches from its middle, and the world model's leeway for one that moved
  const double margin = 0.5 * widest_ + model_.params().move_threshold;
  for (const Occluder& d : occluders(s))
    for (const auto& p : at)
      if (std::hypot(p.first - d.x, p.second - d.y) < d.radius + margin)
        return true;
  return false;
}

bool Executor::goHome(const ArmFeedback& fb, double now)
{
  (void)now;
  if (busy() || !fb.valid)
    return false;
  cmd_ = TaskCommand();
  cmd_.object = "the arm";
  pick_ = place_ = HandPose();
  steps_.clear();
  steps_.push_back(Step{ Step::ESCAPE, {}, {}, 0.0 });
  steps_.push_back(Step{ Step::PLAN, home_, {}, 0.0 });
  phase_ = Phase::NEXT_STEP;
  homing_ = true;
  outcome_.reset();
  path_.clear();
  return true;
}

bool Executor::submit(const TaskCommand& cmd, const ArmFeedback& fb, double now, TaskReport* report)
{
  if (!validate(cmd, report))
    return true;
  if (!fb.valid)
  {
    *report = reject(cmd, "no joint state or arm status has arrived yet: is the arm (arm_sim) running?",
                     TaskReport::NOT_READY);
    return true;
  }
  if (busy() && homing_)
  {
    queued_ = cmd;  // it starts once the arm is home, checked again then
    return false;
  }
  if (home_due_ && hidesTarget(cmd, fb.state) && goHome(fb, now))
  {
    // home_idle: the arm waits where its last command left it, and the camera has not seen what lies
    // in its shadow since it came there (a person may have put something on the part, or taken it):
    // home first, as without home_idle, and the command once it is there, planned from what the
    // camera shows by then
    home_due_ = false;
    queued_ = cmd;
    return false;
  }
  home_due_ = false;
  cmd_ = cmd;
  started_at_ = now;
  bound_ = 0.0;
  world_.expireUnseen(now);
  const bool carry = !held_.empty();  // put-down, or put-in / put-at of the object in the hand
  if (carry)
    cmd_.object = held_;
  const WorldObject* o = model_.find(cmd_.object);
  type_ = o ? o->type : "";
  compartment_.clear();
  if (cmd.verb == TaskCommand::PUT_IN)
  {
    compartment_ = cmd.compartment;
    const auto* cpt = workcell_.compartment(compartment_);
    place_x_ = cpt->x;
    place_y_ = cpt->y;
    if (!carry && workcell_.compartmentAt(o->x, o->y) == cpt)
    {
      *report = result(TaskReport::DONE, cmd_.object + " is already in " + compartment_ + ": nothing to do");
      return true;
    }
  }
  else
  {
    place_x_ = cmd.x;
    place_y_ = cmd.y;
  }
  syncWorld(true);
  Eigen::Isometry3d in_hand = in_hand_;
  double width = held_width_, prefer = place_.ok ? place_.opening_deg : 90.0;
  pick_ = HandPose();
  if (!carry)
  {
    // the grasp and the release are chosen together: a grasp is taken only if the object can be
    // released where it is to go with it (a shallow compartment wants a grasp high up the object)
    if (model_.obscured(cmd_.object))
    {
      *report = result(TaskReport::UNREACHABLE_OBJECT,
                       cmd_.object + ": the camera has seen only a blob it cannot name where it is in the last " +
                           std::to_string(model_.params().blob_frames) +
                           " pictures or more: something lies on or against it; not reached for until it is seen again");
      return true;
    }
    HandPose first_place;
    const std::vector<double> avoid = avoidFor(cmd_.object, now);
    pick_ = pick_place_.pick(cmd_.object, type_, [&](const HandPose& grasp) {
      const Eigen::Isometry3d held =
          world_.scene().linkPoses(grasp.at).at(pick_place_.handLink()).inverse() * grasp.object;
      place_ = pick_place_.place(cmd_.object, type_, held, grasp.held_width, place_x_, place_y_, compartment_,
                                 grasp.opening_deg);
      if (!place_.ok && first_place.why.empty())
        first_place = place_;
      return place_.ok;
    }, avoid);
    if (!pick_.ok && pick_.declined)
      place_ = first_place;  // the object can be grasped, but not released there: say why not
    else if (!pick_.ok)
    {
      if (world_.unseen(pick_.blocker))
      {
        // nothing CSR could move out of the way: where the arm ran into what the camera does not see
        *report = result(TaskReport::UNREACHABLE_OBJECT,
                         cmd_.object + ": " + pick_.why + " (where the arm ran into something the camera does not "
                                                          "see, on or beside it)");
        return true;
      }
      *report = result(pick_.failure, cmd_.object + ": " + pick_.why);
      report->object_in_path = pick_.blocker;
      return true;
    }
  }
  else
    place_ = pick_place_.place(cmd_.object, type_, in_hand, width, place_x_, place_y_, compartment_, prefer);
  if (!place_.ok)
  {
    const bool unseen = world_.unseen(place_.blocker);
    *report = result(unseen ? TaskReport::UNREACHABLE_LOCATION : place_.failure,
                     cmd_.object + ": " + place_.why +
                         (unseen ? " (where the arm ran into something the camera does not see)" : ""));
    report->object_in_path = unseen ? "" : place_.blocker;
    return true;
  }
  steps_.clear();
  if (!carry)
    queuePick();
  queuePlace();
  if (params_.home_after && params_.home_idle <= 0.0)
    steps_.push_back(Step{ Step::PLAN, home_, {}, 0.0 });
  phase_ = Phase::NEXT_STEP;
  outcome_.reset();
  path_.clear();
  return false;
}

void Executor::queuePick()
{
  Step plan{ Step::PLAN, pick_.above, {}, 0.0 };
  steps_.push_back(plan);
  steps_.push_back(Step{ Step::OPEN, {}, {}, pick_.width });
  steps_.push_back(Step{ Step::LINE, {}, pick_.down, 0.0 });
  steps_.push_back(Step{ Step::CLOSE, {}, {}, 0.0 });
  steps_.push_back(Step{ Step::GRASPED, {}, {}, 0.0 });
  std::vector<ArmState> up(pick_.down.rbegin(), pick_.down.rend());
  steps_.push_back(Step{ Step::LINE, {}, up, 0.0 });
}

void Executor::queueRelease(bool there)
{
  std::deque<Step> next;
  if (!there)
  {
    next.push_back(Step{ Step::PLAN, place_.above, {}, 0.0 });
    next.push_back(Step{ Step::LINE, {}, place_.down, 0.0 });
  }
  next.push_back(Step{ Step::RELEASED, {}, {}, 0.0 });
  next.push_back(Step{ Step::OPEN, {}, {}, place_.width });
  std::vector<ArmState> up(place_.down.rbegin(), place_.down.rend());
  next.push_back(Step{ Step::LINE, {}, up, 0.0 });
  steps_.insert(steps_.begin(), next.begin(), next.end());
}

std::vector<std::pair<double, double>> Executor::spotsNear(double x, double y) const
{
  std::vector<std::pair<double, std::pair<double, double>>> s;
  const double margin = types_.count(type_) ? types_.at(type_).footprint() / 2.0 + 0.01 : 0.03;
  for (double r : { 0.05, 0.08, 0.11 })
    for (int k = 0; k < 12; ++k)
    {
      const double px = x + r * std::cos(k * M_PI / 6.0), py = y + r * std::sin(k * M_PI / 6.0);
      if (workcell_.onTable(px, py) && !workcell_.inBin(px, py, margin) && workcell_.inReach(px, py))
        s.push_back({ r, { px, py } });
    }
  std::vector<std::pair<double, double>> out;
  for (const auto& e : s)
    out.push_back(e.second);
  return out;
}

void Executor::queuePlace()
{
  steps_.push_back(Step{ Step::PLACE, {}, {}, 0.0 });
}

std::vector<ArmState> Executor::withFinger(std::vector<ArmState> path, double finger) const
{
  for (auto& s : path)
    s.finger = finger;
  return path;
}

void Executor::syncWorld(bool refined)
{
  if (synced_revision_ == model_.revision() && (!refined || synced_refined_ == model_.refined()))
    return;
  world_.sync(model_);
  synced_revision_ = model_.revision();
  synced_refined_ = model_.refined();
}

std::string Executor::blockerOf(const Contact& c) const
{
  if (c.object.empty() || c.object == held_ || !model_.find(c.object))
    return "";
  return c.object;
}

bool Executor::pieceFree(std::size_t k, const ArmState* from, Contact* c)
{
  ArmState a = from ? *from : pieces_[k][0];
  a.finger = pieces_[k][0].finger;  // as planned: the joint states may lag the gripper
  ArmState b = pieces_[k][1];
  b.finger = a.finger;
  // a re-check, at other states than the plan's: between two of those the arm may come half a step
  // into something, and a world model that did not change there must not stop it (busy, 140 x:
  // "finger_right_link would hit bin" at a state between two the planner had found free)
  return world_.motionValid(a, b, params_.check_resolution, c, nullptr, grasped_, true);
}

void Executor::fail(const ArmFeedback& fb, TaskReport::Outcome outcome, const std::string& blocker,
                    const std::string& detail, std::vector<ArmCommand>* out, bool stop)
{
  (void)fb;
  if (stop)
    out->push_back(ArmCommand{ ArmCommand::STOP, {}, 0.0 });
  phase_ = Phase::NEXT_STEP;
  if (recovering())
  {
    steps_.clear();
    pieces_.clear();
    if (!held_.empty() && params_.recovery != "hold" && return_tries_ < 3)
    {
      // the world moved again while the arm carried the object back: choose again from where it is
      ++return_tries_;
      release_note_.clear();
      steps_.push_back(Step{ Step::ESCAPE, {}, {}, 0.0 });
      steps_.push_back(Step{ Step::RETURN, {}, {}, 0.0 });
      steps_.push_back(Step{ Step::PLAN, home_, {}, 0.0 });
      return;
    }
    outcome_->detail += "; the recovery stopped: " + detail;
    return;
  }
  TaskReport r = result(outcome, detail);
  r.object_in_path = blocker;
  startRecovery(r, stop || !fb.stopped_by.empty());
}

void Executor::startRecovery(const TaskReport& report, bool back_out)
{
  const ArmState back_to = piece_start_;
  const bool had_motion = !pieces_.empty();
  outcome_ = report;
  return_tries_ = 0;
  steps_.clear();
  phase_ = Phase::NEXT_STEP;
  pieces_.clear();
  grasped_.clear();
  release_note_.clear();
  if (back_out && had_motion)
    steps_.push_back(Step{ Step::BACK_OUT, back_to, {}, 0.0 });
  Step escape{ Step::ESCAPE, {}, {}, 0.0 };  // up, out of whatever the hand is near
  escape.rise_clear = back_out;
  steps_.push_back(escape);
  if (!held_.empty() && params_.recovery != "hold")
    steps_.push_back(Step{ Step::RETURN, {}, {}, 0.0 });
  steps_.push_back(Step{ Step::PLAN, home_, {}, 0.0 });
}

bool Executor::startMotion(const ArmFeedback& fb, const std::vector<ArmState>& waypoints,
                           const std::vector<double>& times, double now, std::vector<ArmCommand>* out)
{
  path_ = waypoints;
  pieces_.clear();
  durations_.clear();
  for (std::size_t i = 1; i < waypoints.size(); ++i)
  {
    double t = 0.0;  // the segment's shortest time: its largest joint move over that joint's limit
    for (std::size_t j = 0; j < waypoints[i].q.size() && j < arm_.axes().size(); ++j)
      if (arm_.axes()[j].velocity > 0.0)
        t = std::max(t, std::abs(waypoints[i].q[j] - waypoints[i - 1].q[j]) / arm_.axes()[j].velocity);
    bound_ += t;
  }
  for (std::size_t i = 1; i < waypoints.size(); ++i)
  {
    const double dt = times[i] - times[i - 1];
    if (dt <= 1e-6)
      continue;
    const int n = std::max(1, static_cast<int>(std::ceil(dt / params_.piece_duration)));
    for (int k = 0; k < n; ++k)
    {
      ArmState a = waypoints[i - 1], b = waypoints[i - 1];
      for (std::size_t j = 0; j < a.q.size(); ++j)
      {
        a.q[j] += (waypoints[i].q[j] - waypoints[i - 1].q[j]) * k / n;
        b.q[j] += (waypoints[i].q[j] - waypoints[i - 1].q[j]) * (k + 1) / n;
      }
      pieces_.push_back({ a, b });
      durations_.push_back(dt / n);
    }
  }
  piece_ = 0;
  if (pieces_.empty())
    return false;  // already there
  sendPiece(fb, now, out);
  return true;
}

void Executor::sendPiece(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out)
{
  // the whole rest of the motion goes to the arm as one trajectory (a stop and a round trip between
  // pieces would cost the arm's cycle time, and far faster than real time seconds of plant time); the
  // simulation one step ahead watches it as it goes (tickMotion) and stops the arm before a piece
  // that a changed world model blocks. The path was free in the world model it was planned in.
  // acknowledged once the arm has received this and every trajectory sent before it in this tick (a stop)
  std::uint32_t before = 0;
  for (const auto& c : *out)
    before += c.kind == ArmCommand::GRIPPER ? 0 : 1;
  const double t = sendRest(pieces_[piece_][0], out);
  piece_start_ = pieces_[piece_][0];
  traj_base_ = fb.trajectories + before + 1;
  piece_sent_at_ = now;
  followed_at_ = now;
  sent_wall_ = fb.wall;
  sent_from_ = fb.state;
  resent_ = 0;
  acked_ = false;
  deadline_ = now + t + params_.timeout_margin;
  checked_revision_ = model_.revision();
  checked_to_ = pieces_.size() - 1;  // the whole path was free in the world model it was planned in
}

double Executor::sendRest(const ArmState& from, std::vector<ArmCommand>* out) const
{
  ArmCommand cmd;
  cmd.kind = ArmCommand::TRAJECTORY;
  cmd.points.push_back(TrajectoryPoint{ from.q, 0.0 });
  double t = 0.0;
  for (std::size_t k = piece_; k < pieces_.size(); ++k)
  {
    t += durations_[k];
    cmd.points.push_back(TrajectoryPoint{ pieces_[k][1].q, t });
  }
  out->push_back(cmd);
  return t;
}

double Executor::remaining() const
{
  double t = 0.0;
  for (std::size_t k = piece_; k < durations_.size(); ++k)
    t += durations_[k];
  return t;
}

void Executor::follow(const ArmState& at, double now)
{
  // the path is a polyline in joint space, and the arm moves straight from point to point: the piece
  // it is in is the nearest to it, searched from the one it was in over the pieces within lookahead
  // and the plant time since the last look (the arm goes no faster than its trajectory: far faster
  // than real time seconds of it pass between two ticks, and a search within lookahead alone lost
  // the arm, its piece left behind; the re-check against a changed world model then tested a chord
  // from where the arm was to that piece's end, through the bin's wall: busy, 140 x, without the
  // return home, 6 COLLISIONs and 23 UNREACHABLE_LOCATIONs from it in one run)
  const double window = params_.lookahead + std::max(0.0, now - followed_at_);
  followed_at_ = now;
  double best = std::numeric_limits<double>::infinity(), ahead = 0.0;
  std::size_t k_best = piece_;
  for (std::size_t k = piece_; k < pieces_.size() && ahead <= window + 1e-9; ++k)
  {
    const auto& a = pieces_[k][0].q;
    const auto& b = pieces_[k][1].q;
    double ab = 0.0, ap = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j)
    {
      ab += (b[j] - a[j]) * (b[j] - a[j]);
      ap += (at.q[j] - a[j]) * (b[j] - a[j]);
    }
    const double u = ab > 0.0 ? std::min(1.0, std::max(0.0, ap / ab)) : 1.0;
    double d = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j)
    {
      const double e = at.q[j] - (a[j] + u * (b[j] - a[j]));
      d += e * e;
    }
    if (d <= best + 1e-12 && u < 1.0 - 1e-9)  // at a piece's end the arm is in the next one
    {
      best = d;
      k_best = k;
    }
    ahead += durations_[k];
  }
  if (k_best != piece_)
  {
    piece_ = k_best;
    piece_start_ = pieces_[piece_][0];
  }
}

Executor::Phase Executor::startStep(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out,
                                    std::vector<Change>* changes)
{
  const Step step = steps_.front();
  steps_.pop_front();
  // the fingers as last commanded: /joint_states may not have caught up with the gripper yet
  const double finger = finger_ >= 0.0 ? finger_ : fb.state.finger;
  ArmState from = fb.state;
  from.finger = finger;
  switch (step.kind)
  {
    case Step::PLAN:
      return startPlan(step, from, fb, now, out);
    case Step::LINE:
    case Step::BACK_OUT:
      return startLine(step, from, fb, now, out);
    case Step::OPEN:
    case Step::CLOSE:
      return startGripper(step, fb, now, out);
    case Step::GRASPED:
      return onGrasped(fb);
    case Step::RELEASED:
      return onReleased(changes);
    case Step::PLACE:
      return startPlace(fb, out);
    case Step::RETURN:
      return startReturn(fb);
    case Step::ESCAPE:
      return startEscape(step, from, fb, now, out);
  }
  return Phase::NEXT_STEP;
}

Executor::Phase Executor::startPlan(const Step& step, const ArmState& from, const ArmFeedback& fb, double now,
                                    std::vector<ArmCommand>* out)
{
  syncWorld();
  ArmState goal = step.target;
  goal.finger = from.finger;
  const Plan plan = planner_.plan(from, goal);
  if (!plan.ok && !step.after_escape && plan.failure == Plan::START_IN_CONTACT)
  {
    // the arm starts touching something (an object put against the hand): rise out of it, then plan
    Step again = step;
    again.after_escape = true;
    steps_.push_front(again);
    steps_.push_front(Step{ Step::ESCAPE, {}, {}, 0.0 });
    return Phase::NEXT_STEP;
  }
  if (!plan.ok)
  {
    const std::string blocker = blockerOf(plan.contact);
    const auto outcome = !blocker.empty()                  ? TaskReport::COLLISION :
                         held_.empty() && !recovering() ? TaskReport::UNREACHABLE_OBJECT :
                                                             TaskReport::UNREACHABLE_LOCATION;
    const Eigen::Vector3d a = ik_.tool(from).translation(), b = ik_.tool(goal).translation();
    fail(fb, outcome, blocker,
         cmd_.object + ": " + plan.why + " (the tool from " + at(a.x(), a.y()) + " at " + num(a.z()) + " m to " +
             at(b.x(), b.y()) + " at " + num(b.z()) + " m)",
         out, false);
    return Phase::NEXT_STEP;
  }
  return startMotion(fb, plan.waypoints, plan.times, now, out) ? Phase::MOVING : Phase::NEXT_STEP;
}

Executor::Phase Executor::startLine(const Step& step, const ArmState& from, const ArmFeedback& fb, double now,
                                    std::vector<ArmCommand>* out)
{
  syncWorld();
  std::vector<ArmState> wp{ from };
  if (step.kind == Step::LINE)
  {
    const auto line = withFinger(step.line, from.finger);
    wp.insert(wp.end(), line.begin(), line.end());
    // the line down to a grasp ends touching the object the fingers close on
    grasped_ = held_.empty() && !recovering() && !pick_.down.empty() && step.line.back().q == pick_.at.q ?
                   cmd_.object :
                   "";
    if (grasped_.empty() && params_.blend)
      blendNext(&wp);
  }
  else
  {
    ArmState t = step.target;
    t.finger = from.finger;
    wp.push_back(t);
  }
  if (!startMotion(fb, wp, planner_.timeParameterise(wp), now, out))
    return Phase::NEXT_STEP;
  if (step.kind == Step::LINE)
  {
    // the line was computed when the command began (and what follows it, if blended, just now): the
    // world model may have changed since
    Contact c;
    bool free = true;
    for (std::size_t k = 0; k < pieces_.size() && free; ++k)
      free = pieceFree(k, k == 0 ? &from : nullptr, &c);
    if (!free)
    {
      out->pop_back();  // not sent after all
      fail(fb, blockerOf(c).empty() ? TaskReport::UNREACHABLE_LOCATION : TaskReport::COLLISION, blockerOf(c),
           cmd_.object + ": " + c.link + " would hit " + c.object, out, false);
      return Phase::NEXT_STEP;
    }
  }
  return Phase::MOVING;
}

bool Executor::blendNext(std::vector<ArmState>* wp)
{
  // a line followed by a motion goes as one trajectory with it: no stop and no round trip of messages
  // between them (far faster than real time each is seconds of plant time). After a grasp, the place
  // is chosen now, and up, across and down go as one; after a release, up and home.
  if (steps_.empty() || recovering())
    return false;
  const ArmState end = wp->back();
  if (steps_.front().kind == Step::PLAN)
  {
    ArmState goal = steps_.front().target;
    goal.finger = end.finger;
    const Plan plan = planner_.plan(end, goal);
    if (!plan.ok)
      return false;  // the PLAN step plans again, and reports why if it fails
    wp->insert(wp->end(), plan.waypoints.begin() + 1, plan.waypoints.end());
    steps_.pop_front();
    return true;
  }
  if (steps_.front().kind == Step::PLACE && !held_.empty())
  {
    const HandPose p = pick_place_.place(held_, type_, in_hand_, held_width_, place_x_, place_y_, compartment_,
                                         pick_.ok ? pick_.opening_deg : place_.opening_deg);
    if (!p.ok)
      return false;  // the PLACE step chooses again, and reports why if it fails
    ArmState goal = p.above;
    goal.finger = end.finger;
    const Plan plan = planner_.plan(end, goal);
    if (!plan.ok)
      return false;
    place_ = p;
    steps_.pop_front();  // PLACE
    wp->insert(wp->end(), plan.waypoints.begin() + 1, plan.waypoints.end());
    const auto down = withFinger(place_.down, end.finger);
    wp->insert(wp->end(), down.begin() + 1, down.end());
    queueRelease(true);  // the way there and down is this motion
    return true;
  }
  return false;
}

Executor::Phase Executor::startGripper(const Step& step, const ArmFeedback& fb, double now,
                                       std::vector<ArmCommand>* out)
{
  ArmCommand g;
  g.kind = ArmCommand::GRIPPER;
  g.opening = step.kind == Step::OPEN ? step.width : 0.0;
  out->push_back(g);
  finger_ = step.kind == Step::OPEN ? std::min(step.width / 2.0, arm_.finger().upper) : -1.0;
  grip_base_ = fb.gripper_commands + 1;
  grip_from_ = fb.state.finger;
  acked_ = false;
  sent_wall_ = fb.wall;
  deadline_ = now + arm_.finger().upper / params_.gripper_speed + params_.timeout_margin;
  return Phase::GRIPPING;
}

Executor::Phase Executor::onGrasped(const ArmFeedback& fb)
{
  finger_ = fb.force_switch ? pick_.held_width / 2.0 : arm_.finger().lower;
  if (fb.force_switch)
  {
    held_ = cmd_.object;
    const Eigen::Isometry3d hand = world_.scene().linkPoses(fb.state).at(pick_place_.handLink());
    in_hand_ = hand.inverse() * pick_.object;
    held_width_ = pick_.held_width;
    model_.setHeld(held_);
    syncWorld();
    world_.attach(held_, in_hand_);
    grasped_.clear();
    return Phase::NEXT_STEP;
  }
  // the force switch did not close: the object is not where the world model has it
  outcome_ = result(TaskReport::FAILED_GRASP, cmd_.object + ": the force switch did not close at " +
                                                  at(pick_.object.translation().x(), pick_.object.translation().y()) +
                                                  "; the hand opened and went home");
  steps_.clear();
  steps_.push_back(Step{ Step::OPEN, {}, {}, pick_.width });
  std::vector<ArmState> up(pick_.down.rbegin(), pick_.down.rend());
  steps_.push_back(Step{ Step::LINE, {}, up, 0.0 });
  // out of the camera's view, so that it can see where the object went
  steps_.push_back(Step{ Step::PLAN, home_, {}, 0.0 });
  return Phase::NEXT_STEP;
}

Executor::Phase Executor::onReleased(std::vector<Change>* changes)
{
  const Eigen::Isometry3d& where = place_.object;
  changes->push_back(model_.placed(held_, where.translation().x(), where.translation().y(), yawOf(where)));
  if (!release_note_.empty() && outcome_)
    outcome_->detail += "; " + release_note_;
  release_note_.clear();
  world_.attach("");
  held_.clear();
  syncWorld();
  return Phase::NEXT_STEP;
}

Executor::Phase Executor::startPlace(const ArmFeedback& fb, std::vector<ArmCommand>* out)
{
  syncWorld();
  place_ = pick_place_.place(held_, type_, in_hand_, held_width_, place_x_, place_y_, compartment_,
                             pick_.ok ? pick_.opening_deg : place_.opening_deg);
  if (!place_.ok)
  {
    fail(fb, place_.failure, place_.blocker, cmd_.object + ": " + place_.why, out, false);
    return Phase::NEXT_STEP;
  }
  queueRelease();
  return Phase::NEXT_STEP;
}

Executor::Phase Executor::startReturn(const ArmFeedback& fb)
{
  // where it came from first (a place known to hold it), else the nearest free spot on the table
  syncWorld();
  const double prefer = place_.ok ? place_.opening_deg : pick_.opening_deg;
  std::vector<std::pair<double, double>> spots;
  std::string cpt;
  if (pick_.ok)
  {
    const double px = pick_.object.translation().x(), py = pick_.object.translation().y();
    const auto* c = workcell_.compartmentAt(px, py);
    cpt = c ? c->id : "";
    place_ = pick_place_.place(held_, type_, in_hand_, held_width_, c ? c->x : px, c ? c->y : py, cpt, prefer);
    if (place_.ok)
    {
      release_note_ = held_ + " was put back " + (cpt.empty() ? "at " + at(px, py) : "in " + cpt);
      queueRelease();
      return Phase::NEXT_STEP;
    }
    spots = spotsNear(px, py);
  }
  const Eigen::Vector3d tool = ik_.tool(fb.state).translation();
  const auto here = spotsNear(tool.x(), tool.y());
  spots.insert(spots.end(), here.begin(), here.end());
  for (const auto& sp : spots)
  {
    place_ = pick_place_.place(held_, type_, in_hand_, held_width_, sp.first, sp.second, "", prefer);
    if (place_.ok)
    {
      release_note_ = held_ + " was put down at " + at(sp.first, sp.second);
      queueRelease();
      return Phase::NEXT_STEP;
    }
  }
  if (return_tries_ >= 3 && outcome_)
    outcome_->detail += "; no free place to put " + held_ + " down was found";
  return Phase::NEXT_STEP;
}

Executor::Phase Executor::startEscape(const Step& step, const ArmState& from, const ArmFeedback& fb, double now,
                                      std::vector<ArmCommand>* out)
{
  // straight up from where the hand is, to the approach height: out of what it touches (unchecked: it
  // leaves what it touches below it), or, touching nothing, out from among the objects by the way
  // the hand came down, where a planner finds no way in a crowded bin (checked). Nothing to do if the
  // hand does not point down (it is not among things then) or is at the approach height already
  syncWorld();
  const Eigen::Isometry3d tool = ik_.tool(from);
  const bool touching = !world_.valid(from, nullptr, grasped_);
  const double z = tool.translation().z(), top = params_.pick_place.approach_height;
  // how far up at least, out of what may stand taller than the approach height: touching, 3 cm; after a
  // stop at contact with something the world model did not have, rise_after_contact (how tall it is
  // nobody knows: its mark reaches only up to the grasp point); else to the approach height
  const double rise = step.rise_clear ? params_.rise_after_contact : touching ? 0.03 : 0.0;
  if (tool.linear().col(0).z() > -0.9 || (rise <= 0.0 && z > top - 0.005))
    return Phase::NEXT_STEP;
  const double roll = std::atan2(tool.linear()(1, 1), tool.linear()(0, 1)) / DEG;
  const auto up = pick_place_.line(tool.translation().x(), tool.translation().y(), z, std::max(z + rise, top), roll,
                                   from.finger);
  if (up.empty() && touching)
  {
    fail(fb, TaskReport::COLLISION, "", cmd_.object + ": the arm is in contact and cannot rise out of it", out,
         false);
    return Phase::NEXT_STEP;
  }
  std::vector<ArmState> wp{ from };
  wp.insert(wp.end(), up.begin(), up.end());
  if (!touching)
    for (std::size_t i = 1; i < wp.size(); ++i)
      if (!world_.motionValid(wp[i - 1], wp[i], params_.check_resolution, nullptr, nullptr, grasped_))
        return Phase::NEXT_STEP;  // the way up is not free: the planner finds another
  return startMotion(fb, wp, planner_.timeParameterise(wp), now, out) ? Phase::MOVING : Phase::NEXT_STEP;
}

void Executor::tickGripper(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out)
{
  const bool acknowledged = static_cast<std::int32_t>(fb.gripper_commands - grip_base_) >= 0;
  if (acknowledged && !acked_)
  {
    acked_ = true;
    deadline_ = std::max(deadline_, now + arm_.finger().upper / params_.gripper_speed + params_.timeout_margin);
  }
  if (acknowledged && !fb.moving)
  {
    if (arm_.finger().velocity > 0.0)
      bound_ += std::abs(fb.state.finger - grip_from_) / arm_.finger().velocity;
    phase_ = Phase::NEXT_STEP;
  }
  else if (!acknowledged && fb.wall >= 0.0 && sent_wall_ >= 0.0)
  {
    // not yet heard of: given up in wall-clock time, as an unanswered trajectory is
    if (fb.wall - sent_wall_ > 4.0 * params_.resend_after)
    {
      phase_ = Phase::NEXT_STEP;
      fail(fb, TaskReport::FAILED_GRASP, "", cmd_.object + ": the arm did not acknowledge the gripper command within " +
                                                 num(4.0 * params_.resend_after) +
                                                 " s of wall-clock time (is the arm running?)",
           out, false);
      steps_.clear();
    }
  }
  else if (now > deadline_)
  {
    phase_ = Phase::NEXT_STEP;
    fail(fb, TaskReport::FAILED_GRASP, "", cmd_.object + ": the gripper did not finish within " +
                                               num(params_.timeout_margin) + " s of its time (is the arm running?)",
         out, false);
    steps_.clear();  // an arm that does not answer cannot be recovered
  }
}

std::vector<double> Executor::avoidFor(const std::string& id, double now)
{
  // moved (or gone): the directions that came down on an object where it was say nothing about it
  // now; and like an unseen obstacle's mark they lapse after unseen_life s (what they stopped on may
  // have been something on it after all, since taken away). Every such entry goes, not only id's: an
  // object deleted from the world model is never asked about again
  for (auto it = touched_.begin(); it != touched_.end();)
  {
    const WorldObject* o = model_.find(it->first);
    if (!o || std::hypot(o->x - it->second.x, o->y - it->second.y) > 0.003 ||
        std::abs(std::remainder(o->theta - it->second.theta, 360.0)) > 3.0 ||
        (params_.unseen_life > 0.0 && now - it->second.since > params_.unseen_life))
      it = touched_.erase(it);
    else
      ++it;
  }
  const auto it = touched_.find(id);
  return it == touched_.end() ? std::vector<double>{} : it->second.directions;
}

bool Executor::fingersLeading() const
{
  // the piece the arm was in goes down, nearly straight, with the hand pointing down: the finger tips
  // lead, and what it stopped at is under them. Elsewhere (across, up, a recovery near home) another
  // link may have met it anywhere along the arm, and a mark round the tool would block the wrong spot
  if (piece_ >= pieces_.size())
    return false;
  const Eigen::Isometry3d a = ik_.tool(pieces_[piece_][0]), b = ik_.tool(pieces_[piece_][1]);
  const Eigen::Vector3d d = b.translation() - a.translation();
  return b.linear().col(0).z() < -0.9 && d.z() < 0.0 && std::hypot(d.x(), d.y()) < -d.z();
}

bool Executor::cameDownOnTarget(const ArmState& at)
{
  // the finger tips stopped at the height of the top of the object they go down to grasp, over it
  // (a part standing on it stops the palm on its top, the tips then 3.5 mm above the object's for
  // the 40 mm types: see ExecutorParams::target_reach)
  Eigen::Isometry3d pose;
  const WorldObject* o = model_.find(cmd_.object);
  if (!o || params_.target_reach <= 0.0 || !world_.scene().objectPose(cmd_.object, &pose))
    return false;
  const auto ty = types_.find(o->type);
  if (ty == types_.end())
    return false;
  const double top = pose.translation().z() + ty->second.height() / 2.0;
  const Eigen::Vector3d tool = ik_.tool(at).translation();
  return std::abs(world_.scene().lowest(at, "finger") - top) <= params_.target_reach &&
         std::hypot(tool.x() - o->x, tool.y() - o->y) <= ty->second.footprint() / 2.0 + params_.target_reach;
}

void Executor::tickMotion(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out)
{
  const bool acknowledged = static_cast<std::int32_t>(fb.trajectories - traj_base_) >= 0;
  if (acknowledged)
  {
    follow(fb.state, now);
    if (!acked_)
    {
      acked_ = true;
      deadline_ = std::max(deadline_, now + remaining() + params_.timeout_margin);
    }
  }
  // the one-step-ahead simulation: a changed world model re-checks the rest of the piece the arm is in,
  // and the pieces up to `lookahead` seconds of motion ahead as the arm comes to them
  Contact c;
  if (model_.revision() != checked_revision_)
  {
    checked_revision_ = model_.revision();
    syncWorld();
    ++rechecks_;
    if (!pieceFree(piece_, &fb.state, &c))
    {
      fail(fb, TaskReport::COLLISION, blockerOf(c),
           cmd_.object + ": " + c.link + " would hit " + c.object + "; the arm was stopped", out, true);
      return;
    }
    checked_to_ = piece_;
  }
  // pieces up to checked_to_ are free in the latest world model; those within lookahead are checked
  double ahead = 0.0;
  for (std::size_t k = piece_; k <= checked_to_ && k < pieces_.size(); ++k)
    ahead += durations_[k];
  while (checked_to_ + 1 < pieces_.size() && ahead <= params_.lookahead)
  {
    const std::size_t k = checked_to_ + 1;
    if (!pieceFree(k, nullptr, &c))
    {
      fail(fb, TaskReport::COLLISION, blockerOf(c),
           cmd_.object + ": " + c.link + " would hit " + c.object + " in a piece ahead; the arm was stopped before it",
           out, true);
      return;
    }
    checked_to_ = k;
    ahead += durations_[k];
  }
  if (acknowledged && !fb.moving)
  {
    double err = 0.0;
    for (std::size_t j = 0; j < fb.state.q.size(); ++j)
      err = std::max(err, std::abs(fb.state.q[j] - pieces_.back()[1].q[j]));
    if (!fb.stopped_by.empty())
    {
      // the arm ran into something the world model did not have where it is: find it in the world model
      pieceFree(piece_, &fb.state, &c);
      std::string blocker = blockerOf(c);
      if (blocker.empty() && params_.contact_reach > 0.0)
      {
        // the check passes a touch too shallow for its tolerance: what the model has right there
        std::set<std::string> leave_out{ held_, cmd_.object };
        const std::string near = world_.nearestObject(fb.state, params_.contact_reach, leave_out, grasped_);
        blocker = model_.find(near) ? near : "";
      }
      if (blocker.empty() && held_.empty() && grasped_ == cmd_.object && cameDownOnTarget(fb.state))
      {
        // the fingers came down on the object to grasp: it is a little off where the world model has
        // it, or its outline is; no unseen obstacle on it, and not that direction again
        const WorldObject* o = model_.find(cmd_.object);
        Touched& t = touched_[cmd_.object];
        if (o && t.directions.empty())  // (where it was at this command's start: avoidFor kept it then)
          t = Touched{ o->x, o->y, o->theta, now, {} };
        t.directions.push_back(pick_.opening_deg);
        fail(fb, TaskReport::FAILED_GRASP, "",
             cmd_.object + ": the fingers came down on " + cmd_.object + " itself on the way to grasp it across " +
                 num(pick_.opening_deg) + " deg (the controller names it " + fb.stopped_by +
                 "); that direction is not used for it again while it lies there",
             out, false);
        return;
      }
      const std::string what = blocker.empty() ? fb.stopped_by : blocker;
      std::string mark;
      // nothing the world model has is there: mark the spot. Going down with the finger tips leading,
      // under the tool, up to where the hand stopped (its top a little below the grasp point: the hand
      // where it stopped is not inside it). Otherwise only where the controller says a finger met it
      // (an arm link elsewhere may have met it anywhere along the arm): round that finger, up to a
      // little below the finger tips, which reached it. (Default, seed 2, 130 x: a box a person put on
      // a spare, seen by the camera as one blob it could not name; the fingers met the box's top on
      // their way across to the spare, unmarked, and three more put-ins of it ran into it again.)
      const Eigen::Vector3d tool = ik_.tool(fb.state).translation();
      bool spot = false;
      double mx = 0.0, my = 0.0, top = 0.0;
      if (blocker.empty() && params_.unseen_life > 0.0 && fingersLeading())
      {
        spot = true;
        mx = tool.x();
        my = tool.y();
        top = tool.z() - 0.005;
      }
      else if (blocker.empty() && params_.unseen_life > 0.0 && fb.stopped_link.find("finger") != std::string::npos)
      {
        // the finger's pad: as far from its root as the tool from the roots' midpoint
        const auto finger = [&](const ArmState& s, Eigen::Vector3d* pad) {
          const auto poses = world_.scene().linkPoses(s);
          const auto f = poses.find(fb.stopped_link), l = poses.find("finger_left_link"),
                     r = poses.find("finger_right_link");
          if (f == poses.end() || l == poses.end() || r == poses.end())
            return false;
          *pad = f->second.translation() + ik_.tool(s).translation() -
                 0.5 * (l->second.translation() + r->second.translation());
          return true;
        };
        Eigen::Vector3d pad;
        if (finger(fb.state, &pad))
        {
          spot = true;
          mx = pad.x();
          my = pad.y();
          top = world_.scene().lowest(fb.state, "finger") - 0.005;
          // what it met lies ahead of it: the mark's centre goes that way, the finger at its edge (round
          // the finger itself it took in a spare in the next place, which could not be lifted out)
          Eigen::Vector3d ahead;
          if (piece_ < pieces_.size() && finger(pieces_[piece_][1], &ahead) && (ahead - pad).head<2>().norm() > 1e-4)
          {
            const Eigen::Vector2d d = (ahead - pad).head<2>().normalized();
            mx += d.x() * std::max(0.0, params_.unseen_radius - 0.005);
            my += d.y() * std::max(0.0, params_.unseen_radius - 0.005);
          }
        }
      }
      if (spot)
      {
        const std::string id = world_.markUnseen(mx, my, params_.unseen_radius, top, now + params_.unseen_life);
        Contact home;
        if (!world_.valid(home_, &home) && home.object == id)
        {
          // a mark the arm at home would stand in blocks every command for unseen_life s (busy,
          // predictive, seed 12: the last 290 s of the run): not marked
          world_.removeUnseen(id);
          mark = "; not marked as an unseen obstacle: " + home.link + " would touch it at the home pose";
        }
        else
          mark = "; " + at(mx, my) + " up to " + num(top) + " m is " + id +
                 ", an obstacle the camera does not see, for " + num(params_.unseen_life) + " s";
      }
      fail(fb, TaskReport::COLLISION, blocker,
           cmd_.object + ": the arm stopped at contact with " + what + " (the controller names it " +
               fb.stopped_by + (fb.stopped_link.empty() ? "" : ", met by " + fb.stopped_link) + "; the tool at " +
               at(tool.x(), tool.y()) + ", " + num(tool.z()) + " m)" + mark,
           out, false);
    }
    else if (err <= params_.goal_tolerance)
    {
      piece_ = pieces_.size() - 1;
      phase_ = Phase::NEXT_STEP;
    }
    // else: the joint states lag the status; the next tick sees the arm at the end
  }
  // the arm not answering: in wall-clock time when it is known (far faster than real time a second of
  // plant time is less than a busy machine's delay), else in plant time
  const bool wall_known = fb.wall >= 0.0 && sent_wall_ >= 0.0;
  const double unheard = wall_known ? fb.wall - sent_wall_ : now - piece_sent_at_;
  if (phase_ == Phase::MOVING && !acknowledged && unheard > params_.resend_after && resent_ < 3)
  {
    double moved = 0.0;
    for (std::size_t j = 0; j < fb.state.q.size() && j < sent_from_.q.size(); ++j)
      moved = std::max(moved, std::abs(fb.state.q[j] - sent_from_.q[j]));
    if (moved > params_.goal_tolerance)
    {
      // the arm follows it: the status saying so is only late (a second copy would make the count of
      // the first look like the second's acknowledgement, and the arm go back along the path)
      traj_base_ = fb.trajectories;
    }
    else
    {
      // the arm has not heard of it (a message lost as a connection came up): send it again from where
      // the arm is, which is where it was
      ++resent_;
      sendRest(fb.state, out);
      traj_base_ = fb.trajectories + 1;
      piece_sent_at_ = now;
      sent_wall_ = fb.wall;
    }
  }
  else if (phase_ == Phase::MOVING && !acknowledged && wall_known && unheard > params_.resend_after)
  {
    fail(fb, TaskReport::COLLISION, "", cmd_.object + ": the arm did not acknowledge the trajectory, sent " +
                                            std::to_string(resent_ + 1) + " times, " +
                                            num(params_.resend_after) + " s of wall-clock time apart (is the arm running?)",
         out, true);
    steps_.clear();  // an arm that does not answer cannot be recovered
  }
  else if (phase_ == Phase::MOVING && (acknowledged || !wall_known) && now > deadline_)
  {
    fail(fb, TaskReport::COLLISION, "", cmd_.object + ": the arm did not finish its motion within " +
                                            num(params_.timeout_margin) + " s of its time (is the arm running?)",
         out, true);
    steps_.clear();  // an arm that does not answer cannot be recovered
  }
}

bool Executor::finish(const ArmFeedback& fb, TaskReport* report)
{
  if (!homing_)
    cycle_ = Cycle{ cmd_.id, last_now_ - started_at_, bound_ };
  if (outcome_)
  {
    *report = *outcome_;
    if (outcome_->outcome == TaskReport::COLLISION)
    {
      double err = 0.0;
      for (std::size_t j = 0; j < fb.state.q.size(); ++j)
        err = std::max(err, std::abs(fb.state.q[j] - home_.q[j]));
      if (err < 0.01)
        report->detail += "; the arm is at the home pose";
    }
  }
  else
  {
    *report = result(TaskReport::DONE, cmd_.object + (compartment_.empty() ? " put at " + at(place_x_, place_y_) :
                                                                             " put in " + compartment_));
    report->x = place_.object.translation().x();
    report->y = place_.object.translation().y();
  }
  if (!held_.empty())
    report->detail += "; the hand still holds " + held_ + " (put-down puts it on the table)";
  report->held = held_;
  phase_ = Phase::IDLE;
  outcome_.reset();
  pieces_.clear();
  path_.clear();
  if (homing_)
  {
    homing_ = false;
    home_due_ = false;
    if (queued_)
    {
      // a command came on the way home: it starts now, and a report it has at once goes out now
      const TaskCommand next = *queued_;
      queued_.reset();
      return submit(next, fb, last_now_, report);
    }
    return false;  // homing: nobody asked, nobody is told
  }
  if (params_.home_after && params_.home_idle > 0.0)
  {
    home_due_ = true;
    idle_since_ = last_now_;
  }
  return true;
}

bool Executor::tick(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out, TaskReport* report,
                    std::vector<Change>* changes)
{
  last_now_ = now;
  if (phase_ == Phase::IDLE && home_due_ && now - idle_since_ >= params_.home_idle)
  {
    double err = 0.0;
    for (std::size_t j = 0; j < fb.state.q.size() && j < home_.q.size(); ++j)
      err = std::max(err, std::abs(fb.state.q[j] - home_.q[j]));
    // no command for home_idle s: home, out of the camera's view (unless it is there, or holds
    // something); with no feedback yet, at a later tick
    if (err < 0.01 || !held_.empty() || goHome(fb, now))
      home_due_ = false;
  }
  switch (phase_)
  {
    case Phase::IDLE:
      return false;
    case Phase::GRIPPING:
      tickGripper(fb, now, out);
      break;
    case Phase::MOVING:
      tickMotion(fb, now, out);
      break;
    case Phase::NEXT_STEP:
      break;
  }
  while (phase_ == Phase::NEXT_STEP)
  {
    if (steps_.empty())
      return finish(fb, report);
    phase_ = startStep(fb, now, out, changes);
  }
  return false;
}

}  // namespace tlrps_control
