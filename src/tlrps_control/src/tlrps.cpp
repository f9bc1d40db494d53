#include "tlrps_control/tlrps.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tlrps_control
{
WorldModelParams worldModelParams(WorldModelParams p, const workcell_description::ComponentTypes& types,
                                  const workcell_description::Workcell& workcell)
{
  p.symmetry = symmetries(types);
  for (const auto& kv : types)
    p.radius[kv.first] = kv.second.footprint() / 2.0;
  // a detection in the next compartment is not this object: on large.yaml's 19 mm pitch, a part that
  // was not seen for a frame was else taken to have moved to a neighbour misread as its type, and CSR
  // sent the arm to take it out of there
  const double pitch = std::min(workcell.pitch_x, workcell.pitch_y);
  if (pitch > 0.0)
    p.gate = std::min(p.gate, 0.5 * pitch);
  return p;
}

Tlrps::Tlrps(const ArmModel& arm, const workcell_description::ComponentTypes& types,
             const workcell_description::Workcell& workcell, const TlrpsParams& params, const TlrpsLog& log)
  : arm_(arm)
  , types_(types)
  , workcell_(workcell)
  , params_(params)
  , log_(log)
  , model_(worldModelParams(params.world_model, types_, workcell_))
  , exec_(arm_, types_, workcell_, model_, params.executor)
{
  const auto scrap = workcell_.areas.find("scrap");
  if (scrap != workcell_.areas.end())
  {
    const workcell_description::Area area = scrap->second;
    model_.setTakenAway([area](double x, double y) { return area.contains(x, y); });
  }
}

void Tlrps::frame(const workcell_lcm::Workspace& ws)
{
  std::vector<Detection> dets;
  for (const auto& d : ws.detections)
  {
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.theta))
    {
      log_.error("frame " + std::to_string(ws.frame) + ": a " + d.type + " detection has a non-finite pose; ignored");
      continue;
    }
    if (d.type != "unknown" && !types_.count(d.type))
    {
      log_.error("frame " + std::to_string(ws.frame) + ": unknown component type '" + d.type + "'; ignored");
      continue;
    }
    dets.push_back(d);
  }
  const double taken = ws.utime > 0 ? static_cast<double>(ws.utime) * 1e-6 : -1.0;
  if (interrupted_ && !restored_hand_)
  {
    // carrying on from a TLRPS stopped in a command, before the arm has said whether the fingers are
    // closed on its object (the state file can be a moment older than the grasp): the picture may not
    // show on the table a part that is in the hand, and a Delete of it would follow
    ++stale_;
    return;
  }
  if (taken >= 0.0 && taken < hand_changed_at_)
  {
    // taken before the arm last took or let go of something: it shows the object where it no longer
    // is (still in the hand, or not yet), and would move it back or add it twice
    ++stale_;
    return;
  }
  // what hid the table in this picture (it arrives late, by the camera's and the classifier's latency:
  // many poses later at a high real-time factor). Nothing is added where the arm, or what it held, was
  // when the picture was taken; nothing is deleted that the arm hid then or since
  std::vector<Occluder> since = exec_.occluders(feedback_.state), then;
  std::size_t poses = 1;
  if (taken >= 0.0 && !seen_.empty())
  {
    const double from = taken - params_.occlusion_before, to = taken + params_.occlusion_after;
    for (std::size_t i = 0; i < seen_.size(); ++i)
    {
      // an entry holds from its stamp until the next one's
      const double until = i + 1 < seen_.size() ? seen_[i + 1].stamp : 1e300;
      if (until < from)
        continue;
      since.insert(since.end(), seen_[i].discs.begin(), seen_[i].discs.end());
      ++poses;
      if (seen_[i].stamp <= to)
        then.insert(then.end(), seen_[i].discs.begin(), seen_[i].discs.end());
    }
  }
  const auto changes = model_.update(dets, since, then.empty() ? nullptr : &then, taken);
  for (const auto& id : model_.newlyMissed())
  {
    // why a Delete may follow: where the arm was, as far as TLRPS knows, beside where the object is
    const WorldObject* o = model_.find(id);
    double nearest = 1e9;
    for (const auto& d : since)
      nearest = std::min(nearest, std::hypot(d.x - o->x, d.y - o->y) - d.radius);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "world model: %s not seen at (%.3f, %.3f) in the picture of %.2f s; of the arm's %zu poses since "
                  "%.2f s the nearest is %.3f m from it",
                  id.c_str(), o->x, o->y, taken, poses, taken - params_.occlusion_before, nearest);
    log_.info(buf);
  }
  for (const auto& c : changes)
  {
    char buf[160];
    if (c.kind == Change::ADD)
    {
      std::snprintf(buf, sizeof buf, "world model: %s added at (%.3f, %.3f)", c.object.c_str(), c.x, c.y);
      const WorldObject* o = model_.find(c.object);
      log_.info(std::string(buf) + (o && !o->under.empty() ? ", on top of " + o->under + " (a part put on it)" : ""));
    }
    else if (c.kind == Change::MOVE)
    {
      std::snprintf(buf, sizeof buf, "world model: %s moved to (%.3f, %.3f, %.0f deg)", c.object.c_str(), c.x, c.y,
                    c.theta);
      log_.info(buf);
    }
    else if (c.kind == Change::DELETE)
      log_.info("world model: " + c.object + " deleted (not seen for " +
                std::to_string(params_.world_model.delete_frames) + " frames)");
    else if (c.kind == Change::FAIL)
      log_.info("the component in " + c.object + " stopped operating where it is");
  }
  pending_.insert(pending_.end(), changes.begin(), changes.end());
  snapshot_utime_ = ws.utime;
  ++frames_;
  // a picture counts toward the first update when it was taken with the arm home, and the arm's poses
  // before (which hide what is under them in it) are the home pose too
  const double settled = homed_at_ + (params_.home_at_start ? params_.occlusion_before : 0.0);
  if (homed_ && (taken < 0.0 || taken >= settled))
    ++frames_at_home_;
}

bool Tlrps::health(const std::vector<std::string>& compartments, const std::vector<bool>& operating, std::string* why,
                   double stamp)
{
  if (compartments.size() != operating.size())
  {
    *why = std::to_string(compartments.size()) + " compartments and " + std::to_string(operating.size()) + " flags";
    return false;
  }
  std::map<std::string, bool> flags;
  for (std::size_t i = 0; i < compartments.size(); ++i)
  {
    if (!workcell_.compartment(compartments[i]))
    {
      log_.error("/workcell/health names unknown compartment '" + compartments[i] + "'; ignored");
      continue;
    }
    flags[compartments[i]] = operating[i];
  }
  model_.health(
      flags,
      [this](double x, double y) {
        const auto* c = workcell_.compartmentAt(x, y);
        return c ? c->id : std::string();
      },
      stamp);
  return true;
}

bool Tlrps::joints(const std::vector<std::string>& names, const std::vector<double>& positions, std::string* why,
                   double stamp)
{
  if (names.size() != positions.size())
  {
    *why = std::to_string(names.size()) + " names and " + std::to_string(positions.size()) + " positions";
    return false;
  }
  const auto& axes = arm_.axes();
  int found = 0;
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    // a non-finite position ends the message where it is (what came before it is kept)
    if (!std::isfinite(positions[i]))
      return true;
    for (std::size_t j = 0; j < axes.size(); ++j)
      if (names[i] == axes[j].name)
      {
        feedback_.state.q[j] = positions[i];
        ++found;
      }
    if (names[i] == arm_.finger().name)
      feedback_.state.finger = positions[i];
  }
  have_joints_ = have_joints_ || found == static_cast<int>(axes.size());
  if (stamp >= 0.0 && have_joints_)
  {
    // a clock that went back (a replayed bag restarted) starts the history afresh
    if (!seen_.empty() && stamp < seen_.back().stamp)
    {
      seen_.clear();
      hand_changed_at_ = -1.0;
    }
    double moved = 1.0;
    if (!seen_.empty())
    {
      const ArmState& last = seen_.back().state;
      moved = std::abs(last.finger - feedback_.state.finger) * 10.0;
      for (std::size_t j = 0; j < last.q.size(); ++j)
        moved = std::max(moved, std::abs(last.q[j] - feedback_.state.q[j]));
    }
    if (!seen_.empty() && seen_.back().held != exec_.held())
      hand_changed_at_ = stamp;
    if (moved >= 0.03 || seen_.back().held != exec_.held())
      seen_.push_back(Seen{ stamp, feedback_.state, exec_.held(), exec_.occluders(feedback_.state) });
    while (seen_.size() > 1 && seen_[1].stamp < stamp - 30.0)
      seen_.pop_front();
  }
  return true;
}

void Tlrps::status(bool moving, bool force_switch, const std::string& stopped_by, std::uint32_t trajectories,
                   std::uint32_t gripper_commands, const std::string& stopped_link)
{
  feedback_.moving = moving;
  feedback_.force_switch = force_switch;
  feedback_.stopped_by = stopped_by;
  feedback_.stopped_link = stopped_by.empty() ? "" : stopped_link;
  feedback_.trajectories = trajectories;
  feedback_.gripper_commands = gripper_commands;
  have_status_ = true;
}

ArmFeedback Tlrps::feedback(bool arm_connected, double wall) const
{
  ArmFeedback fb = feedback_;
  fb.wall = wall;
  // the arm must hear us too: a message published before its subscription connects is lost
  fb.valid = have_joints_ && have_status_ && arm_connected;
  return fb;
}

bool Tlrps::command(const TaskCommand& cmd, bool arm_connected, double now, TaskReport* report, double wall)
{
  ArmFeedback fb = feedback(arm_connected, wall);
  fb.valid = fb.valid && homed_;
  return exec_.submit(cmd, fb, now, report);
}

TaskReport Tlrps::refuse(const TaskCommand& cmd, const std::string& detail) const
{
  TaskReport r;
  r.command_id = cmd.id;
  r.source = cmd.source;
  r.outcome = TaskReport::REJECTED;
  r.rejection = TaskReport::WRONG;
  r.object = cmd.object;
  r.x = cmd.x;
  r.y = cmd.y;
  r.held = exec_.held();
  r.detail = detail;
  return r;
}

bool Tlrps::setControl(const std::string& mode, std::string* detail)
{
  const std::string before = exec_.mode();
  if (!exec_.setMode(mode, detail))
    return false;
  if (before != mode)
    resync_ = true;  // the source taking control over learns the world as it is now: a full update
  return true;
}

void Tlrps::requestFull()
{
  resync_ = true;
}

std::string Tlrps::state(double now, const std::string& key) const
{
  std::ostringstream s;
  s.precision(17);
  s << "tlrps_state 1\nkey " << key << "\nstamp " << now << "\nseq " << seq_ << "\n";
  const WorldModel::Saved w = model_.saved();
  for (const auto& kv : w.counters)
    s << "counter " << kv.first << " " << kv.second << "\n";
  for (const auto& kv : w.objects)
    s << "object " << kv.first << " " << kv.second.type << " " << kv.second.x << " " << kv.second.y << " "
      << kv.second.theta << " " << (kv.second.held ? 1 : 0) << " "
      << (kv.second.under.empty() ? "-" : kv.second.under) << "\n";
  const Executor::Hand hand = restored_hand_ ? *restored_hand_ : exec_.hand();
  if (!hand.held.empty())
  {
    s << "hand " << hand.held << " " << hand.width;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        s << " " << hand.in_hand.matrix()(r, c);
    s << "\n";
  }
  const TaskCommand* cmd = interrupted_ ? &*interrupted_ : exec_.inFlight();
  if (cmd)
    s << "command " << cmd->id << " " << (cmd->source.empty() ? "-" : cmd->source) << " " << cmd->verb << " "
      << (cmd->object.empty() ? "-" : cmd->object) << "\n";
  return s.str();
}

Tlrps::StateRevision Tlrps::stateRevision() const
{
  const TaskCommand* cmd = interrupted_ ? &*interrupted_ : exec_.inFlight();
  const Executor::Hand hand = restored_hand_ ? *restored_hand_ : exec_.hand();
  return StateRevision{ model_.revision(), seq_, cmd ? static_cast<long long>(cmd->id) : -1LL, hand.held };
}

bool Tlrps::restore(const std::string& text, double now, double max_age, const std::string& key, std::string* why)
{
  std::istringstream in(text);
  std::string line, got_key;
  double stamp = -1.0;
  std::uint32_t seq = 0;
  WorldModel::Saved w;
  std::optional<Executor::Hand> hand;
  std::optional<TaskCommand> cmd;
  int n = 0;
  while (std::getline(in, line))
  {
    ++n;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    bool ok = true;
    if (n == 1)
      ok = word == "tlrps_state";
    else if (word == "key")
      std::getline(ls >> std::ws, got_key);
    else if (word == "stamp")
      ok = static_cast<bool>(ls >> stamp);
    else if (word == "seq")
      ok = static_cast<bool>(ls >> seq);
    else if (word == "counter")
    {
      std::string type;
      int k;
      ok = static_cast<bool>(ls >> type >> k) && types_.count(type);
      if (ok)
        w.counters[type] = k;
    }
    else if (word == "object")
    {
      WorldObject o;
      int held;
      ok = static_cast<bool>(ls >> o.id >> o.type >> o.x >> o.y >> o.theta >> held) && types_.count(o.type) &&
           std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.theta);
      o.held = held != 0;
      std::string under;
      if (ok && ls >> under && under != "-")
        o.under = under;   // what it rests on (absent in a state of an older TLRPS)
      if (ok)
        w.objects[o.id] = o;
    }
    else if (word == "hand")
    {
      Executor::Hand h;
      ok = static_cast<bool>(ls >> h.held >> h.width);
      for (int r = 0; r < 4 && ok; ++r)
        for (int c = 0; c < 4 && ok; ++c)
          ok = static_cast<bool>(ls >> h.in_hand.matrix()(r, c));
      if (ok)
        hand = h;
    }
    else if (word == "command")
    {
      TaskCommand c;
      ok = static_cast<bool>(ls >> c.id >> c.source >> c.verb >> c.object);
      if (c.source == "-")
        c.source.clear();
      if (c.object == "-")
        c.object.clear();
      if (ok)
        cmd = c;
    }
    else if (!word.empty())
      ok = false;
    if (!ok)
    {
      *why = "line " + std::to_string(n) + " is malformed: '" + line + "'";
      return false;
    }
  }
  if (n == 0)
  {
    *why = "it is empty";
    return false;
  }
  if (got_key != key)
  {
    *why = "it is of another workcell ('" + got_key + "')";
    return false;
  }
  if (stamp < 0.0 || stamp > now + 1e-6 || now - stamp > max_age)
  {
    *why = "it was written at " + std::to_string(stamp) + " s, not within " + std::to_string(max_age) +
           " s before now (" + std::to_string(now) + " s): another run";
    return false;
  }
  if (hand && !w.objects.count(hand->held))
  {
    *why = "the hand holds '" + hand->held + "', which is not among its objects";
    return false;
  }
  model_.restore(w);
  seq_ = seq;
  restored_hand_ = hand;
  interrupted_ = cmd;
  if (!hand)
    model_.setHeld("");
  return true;
}

bool Tlrps::tick(double now, bool arm_connected, std::vector<ArmCommand>* out, TaskReport* report, UpdateOut* update,
                 double wall)
{
  const ArmFeedback fb = feedback(arm_connected, wall);
  bool restart_report = false;
  if ((restored_hand_ || interrupted_) && fb.valid)
  {
    // carrying on from a previous TLRPS: the hand as the arm has it, then the one report of its command
    std::string note;
    if (restored_hand_)
    {
      std::string why;
      if (fb.force_switch && exec_.adoptHand(*restored_hand_, &why))
        note = "; the hand holds " + restored_hand_->held;
      else
      {
        model_.setHeld("");
        note = "; the hand no longer holds " + restored_hand_->held + (why.empty() ? "" : " (" + why + ")");
      }
      log_.info("carrying on from the previous TLRPS" + note);
      restored_hand_.reset();
    }
    else if (interrupted_ && fb.force_switch && !interrupted_->object.empty())
    {
      // the fingers closed on its object before the previous TLRPS had the gripper's answer: the hand
      // holds it (else the world model, not seeing it on the table, would delete a part in the hand)
      std::string why;
      if (exec_.adoptGrasp(interrupted_->object, fb.state, &why))
        note = "; the hand holds " + interrupted_->object + " (it closed on it as the previous TLRPS stopped)";
      else
        note = "; the fingers are closed on something, not " + interrupted_->object + " (" + why + ")";
      log_.info("carrying on from the previous TLRPS" + note);
    }
    if (interrupted_)
    {
      TaskReport r;
      r.command_id = interrupted_->id;
      r.source = interrupted_->source;
      r.outcome = TaskReport::REJECTED;
      r.rejection = TaskReport::NOT_READY;
      r.object = interrupted_->object;
      r.held = exec_.held();
      r.detail = "TLRPS restarted while carrying out command " + std::to_string(interrupted_->id) + note +
                 ": send it again";
      *report = r;
      restart_report = true;
      interrupted_.reset();
    }
  }
  // at start the arm goes home first, out of the camera's view: the first full update is of the
  // scene as the camera sees it then
  if (!params_.home_at_start && !homing_started_)
    homing_started_ = true;  // nothing to wait for
  else if (!homing_started_ && fb.valid && exec_.goHome(fb, now))
  {
    homing_started_ = true;
    log_.info("the arm goes to its home pose");
  }
  if (homing_started_ && !homed_ && !exec_.busy())
  {
    homed_ = true;
    homed_at_ = now;
    frames_at_home_ = 0;
    log_.info("the arm is home");
  }
  std::vector<Change> own;
  TaskReport executed;
  const bool ended = exec_.tick(fb, now, out, &executed, &own);
  if (ended)
    *report = executed;
  for (const auto& c : own)
    if (!c.object.empty())
      pending_.push_back(c);

  update->seq = 0;
  // the first update waits until the world model has seen the scene with the arm home
  const bool ready = homed_ && frames_at_home_ >= static_cast<unsigned long>(params_.initial_frames);
  const bool periodic = sent_full_ && !resync_ && params_.full_update_period > 0.0 &&
                        (now - last_full_ >= params_.full_update_period || now < last_full_);
  const bool full = !sent_full_ || resync_ || periodic;
  if (ready && (full || !pending_.empty()))
  {
    update->full = full;
    update->seq = ++seq_;
    update->stamp_utime = snapshot_utime_;
    update->changes = full ? model_.full(workcell_.x, workcell_.y, workcell_.theta,
                                         [this](double x, double y) {
                                           const auto* c = workcell_.compartmentAt(x, y);
                                           return c ? c->id : std::string();
                                         }) :
                             pending_;
    if (full && !periodic)  // the periodic ones are not worth a line each
      log_.info("full update " + std::to_string(seq_) + ": the workcell and " +
                std::to_string(model_.objects().size()) + " objects");
    if (full)
      last_full_ = now;
    sent_full_ = true;
    resync_ = false;
    pending_.clear();
  }
  return ended || restart_report;
}

}  // namespace tlrps_control
