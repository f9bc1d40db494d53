#include "tlrps_control/world_model.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace tlrps_control
{
namespace
{
/** @brief The smallest turn between two orientations of a shape that repeats every `period` degrees
 *  (0: a shape that looks the same at any turn, 360: none repeats). */
double angleDiff(double a, double b, double period)
{
  if (period <= 0.0)
    return 0.0;
  double d = std::fmod(std::abs(a - b), period);
  return d > period / 2.0 ? period - d : d;
}

/** @brief The turn from b to a, signed, the least of those that give the same outline. */
double signedAngleDiff(double a, double b, double period)
{
  return period <= 0.0 ? 0.0 : std::remainder(a - b, period);
}
}  // namespace

WorldModel::WorldModel(const WorldModelParams& params) : params_(params)
{
}

bool WorldModel::hidden(double x, double y, const std::vector<Occluder>& occ, double margin)
{
  // squared distances: it is asked for every object at rest in every picture, against every disc
  for (const auto& o : occ)
  {
    const double r = o.radius + margin, dx = x - o.x, dy = y - o.y;
    if (dx * dx + dy * dy <= r * r)
      return true;
  }
  return false;
}

double WorldModel::period(const std::string& type) const
{
  const auto it = params_.symmetry.find(type);
  return it == params_.symmetry.end() ? 360.0 : it->second;
}

bool WorldModel::obscured(const std::string& id) const
{
  const auto it = objects_.find(id);
  return params_.blob_frames > 0 && it != objects_.end() && it->second.blob >= params_.blob_frames;
}

bool WorldModel::carries(const std::string& id) const
{
  for (const auto& kv : objects_)
    if (!kv.second.held && kv.second.under == id)
      return true;
  return false;
}

const WorldObject* WorldModel::find(const std::string& id) const
{
  const auto it = objects_.find(id);
  return it == objects_.end() ? nullptr : &it->second;
}

std::vector<Change> WorldModel::update(const std::vector<Detection>& all, const std::vector<Occluder>& occluders,
                                       const std::vector<Occluder>* add_occluders, double taken)
{
  const std::vector<Occluder>& arm_in_picture = add_occluders ? *add_occluders : occluders;
  newly_missed_.clear();
  std::vector<Detection> dets;
  for (const auto& d : all)
    if (d.type != "unknown" && d.confidence >= params_.min_confidence && std::isfinite(d.x) && std::isfinite(d.y) &&
        std::isfinite(d.theta))
      dets.push_back(d);

  // every (object, detection) pair of the same type within the gate, nearest first
  std::vector<std::tuple<double, std::string, std::size_t>> pairs;
  for (const auto& kv : objects_)
  {
    if (kv.second.held)
      continue;
    for (std::size_t i = 0; i < dets.size(); ++i)
    {
      if (dets[i].type != kv.second.type)
        continue;
      const double d = std::hypot(dets[i].x - kv.second.x, dets[i].y - kv.second.y);
      if (d <= params_.gate)
        pairs.emplace_back(d, kv.first, i);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  // where the arm may hide anything in this picture: the box round its discs first (the discs are the
  // arm's poses over the picture's span, hundreds of them, and an object at rest is asked every time)
  double ox0 = 1e9, ox1 = -1e9, oy0 = 1e9, oy1 = -1e9, orad = 0.0;
  for (const auto& oc : occluders)
  {
    ox0 = std::min(ox0, oc.x);
    ox1 = std::max(ox1, oc.x);
    oy0 = std::min(oy0, oc.y);
    oy1 = std::max(oy1, oc.y);
    orad = std::max(orad, oc.radius);
  }
  const auto underArm = [&](double x, double y, double margin) {
    const double m = orad + margin;
    return !occluders.empty() && x >= ox0 - m && x <= ox1 + m && y >= oy0 - m && y <= oy1 + m &&
           hidden(x, y, occluders, margin);
  };
  std::set<std::string> matched_objects;
  std::vector<bool> used(dets.size(), false);
  std::vector<Change> changes;
  for (const auto& p : pairs)
  {
    const std::string& id = std::get<1>(p);
    const std::size_t i = std::get<2>(p);
    if (used[i] || matched_objects.count(id))
      continue;
    used[i] = true;
    matched_objects.insert(id);
    WorldObject& o = objects_[id];
    o.missed = 0;
    if (std::get<0>(p) > params_.move_threshold || angleDiff(dets[i].theta, o.theta, period(o.type)) > params_.move_threshold_deg)
    {
      o.x = dets[i].x;
      o.y = dets[i].y;
      o.theta = dets[i].theta;
      o.samples = 1;
      changes.push_back(Change{ Change::MOVE, id, "", o.x, o.y, o.theta });
    }
    else if (params_.refine_frames > 1)
    {
      // at rest: the mean of its detections (a running mean, then a moving one over refine_frames), unless
      // the arm hides any of it (a partly hidden object is seen off its centre)
      const auto r = params_.radius.find(o.type);
      if (underArm(o.x, o.y, (r == params_.radius.end() ? 0.0 : r->second) + params_.move_threshold))
        continue;
      o.samples = std::min(o.samples + 1, params_.refine_frames);
      ++refined_;
      const double w = 1.0 / o.samples;
      o.x += w * (dets[i].x - o.x);
      o.y += w * (dets[i].y - o.y);
      const double per = period(o.type);
      if (per > 0.0)
        o.theta = std::fmod(std::fmod(o.theta + w * signedAngleDiff(dets[i].theta, o.theta, per), per) + per, per);
    }
  }

  // objects nobody saw: deleted after delete_frames, unless the camera could not see them
  for (auto it = objects_.begin(); it != objects_.end();)
  {
    WorldObject& o = it->second;
    // a blob the classifier could not name (partly hidden, say), or read as another type, where an
    // object is: something is there
    bool glimpsed = false, blob = false;  // blob: one the classifier could not name, where it is
    for (const auto& d : all)
    {
      if (!std::isfinite(d.x) || !std::isfinite(d.y))
        continue;
      const double r = std::hypot(d.x - o.x, d.y - o.y);
      blob = blob || ((d.type == "unknown" || d.confidence < params_.min_confidence) && r <= params_.gate);
      glimpsed = glimpsed || blob || (d.type != o.type && r < params_.min_separation);
    }
    if (glimpsed)
      o.missed = 0;
    // only another type seen right on it (and not it): a misread, or a part put on top of it
    bool other_on = false;
    for (const auto& d : dets)
      other_on = other_on || (d.type != o.type && std::hypot(d.x - o.x, d.y - o.y) < params_.min_separation);
    if (matched_objects.count(it->first) || o.held || !other_on)
      o.covered = 0;
    else if (!hidden(o.x, o.y, occluders))
      ++o.covered;
    const auto r = params_.radius.find(o.type);
    // the object may be up to move_threshold from where the model has it (smaller displacements are
    // not a Move): hidden if the arm hides any of it there
    const bool in_view =
        !hidden(o.x, o.y, occluders, (r == params_.radius.end() ? 0.0 : r->second) + params_.move_threshold);
    const bool missing = !glimpsed && !matched_objects.count(it->first) && !o.held && in_view;
    if (matched_objects.count(it->first) || o.held || (in_view && !blob))
      o.blob = 0;
    else if (in_view)
      ++o.blob;  // (under the arm: neither, as it was)
    if (missing && ++o.missed == 1)
      newly_missed_.push_back(it->first);
    if (missing && o.missed >= params_.delete_frames)
    {
      changes.push_back(Change{ Change::DELETE, it->first, "", 0.0, 0.0, 0.0 });
      for (auto& kv : objects_)
        if (kv.second.under == it->first)
          kv.second.under.clear();   // it was not under it after all (taken away, or another part's place)
      it = objects_.erase(it);
      continue;
    }
    ++it;
  }

  // detections nobody explains: candidates, added once seen in add_frames consecutive frames
  std::vector<Candidate> next;
  for (std::size_t i = 0; i < dets.size(); ++i)
  {
    if (used[i])
      continue;
    const Detection& d = dets[i];
    // the object the hand has just taken, still seen where it was (the camera lags the gripper): not new
    bool in_hand = false;
    for (const auto& kv : objects_)
      in_hand = in_hand || (kv.second.held && kv.second.type == d.type &&
                            std::hypot(kv.second.x - d.x, kv.second.y - d.y) <= params_.gate);
    // nor is anything seen where the arm is: partly hidden, or held in the hand and carried along;
    // nor a detection of another type right where a known object is (the same object, misread; one of
    // the same type there is another, stacked on it)
    // (unless it has been seen so for stack_frames: a part put on it, which rests on it; or the known
    // object is seen itself in the same picture: two parts, not one misread, the other put on or
    // against it, which a vision that sees the lower one too reports at once: truth_vision. Default,
    // seed 2, at 300 x: a person's move put box-4 on a spare, the box was never added, and four
    // put-ins of the spare ran into it)
    bool on_known = false;
    std::string base;
    for (const auto& kv : objects_)
      if (!kv.second.held && kv.second.type != d.type &&
          std::hypot(kv.second.x - d.x, kv.second.y - d.y) < params_.min_separation)
      {
        if ((kv.second.covered >= params_.stack_frames || matched_objects.count(kv.first)) && !carries(kv.first))
          base = kv.first;
        else
          on_known = true;
      }
    if (in_hand || on_known || hidden(d.x, d.y, arm_in_picture))
      continue;
    int frames = 1;
    for (auto& c : candidates_)
      if (c.type == d.type && c.frames > 0 && std::hypot(c.x - d.x, c.y - d.y) <= params_.gate)
      {
        frames = c.frames + 1;
        c.frames = 0;  // consumed
        break;
      }
    if (frames >= params_.add_frames)
    {
      // an object of this type that is missing (not seen for a frame or more, neither hidden nor held)
      // while this one appears elsewhere: the same one, moved (a person put it elsewhere), not a new
      // one. (A new id would make a failed part moved out of the scrap area a fresh spare to CSR.) But
      // not one missing from where parts are taken away (setTakenAway): it was taken.
      std::string moved;
      int longest = 0;
      for (const auto& kv : objects_)
        if (kv.second.type == d.type && !kv.second.held && kv.second.missed > longest &&
            !matched_objects.count(kv.first) && !(taken_away_ && taken_away_(kv.second.x, kv.second.y)))
        {
          moved = kv.first;
          longest = kv.second.missed;
        }
      if (!moved.empty())
      {
        WorldObject& o = objects_[moved];
        o.x = d.x;
        o.y = d.y;
        o.theta = d.theta;
        o.missed = 0;
        o.samples = 1;
        o.under = base;
        matched_objects.insert(moved);
        changes.push_back(Change{ Change::MOVE, moved, "", o.x, o.y, o.theta });
        continue;
      }
      WorldObject o;
      o.id = d.type + "-" + std::to_string(++counters_[d.type]);
      o.type = d.type;
      o.x = d.x;
      o.y = d.y;
      o.theta = d.theta;
      o.under = base;
      objects_[o.id] = o;
      changes.push_back(Change{ Change::ADD, o.id, o.type, o.x, o.y, o.theta });
    }
    else
      next.push_back(Candidate{ d.type, d.x, d.y, d.theta, frames });
  }
  candidates_ = next;

  // compartments that stopped operating: a Fail once their component is seen there again, none if
  // it left (lifted out, taken away, moved)
  for (auto it = suspects_.begin(); it != suspects_.end();)
  {
    const auto o = objects_.find(it->second.object);
    if (o == objects_.end() || o->second.held || !compartment_at_ ||
        compartment_at_(o->second.x, o->second.y) != it->first)
    {
      it = suspects_.erase(it);
      continue;
    }
    const bool after = taken < 0.0 || it->second.since < 0.0 || taken >= it->second.since;
    if (after && matched_objects.count(o->first) && ++it->second.seen >= params_.fail_frames)
    {
      changes.push_back(Change{ Change::FAIL, it->first, "", 0.0, 0.0, 0.0 });
      it = suspects_.erase(it);
      continue;
    }
    ++it;
  }
  if (!changes.empty())
    ++revision_;
  return changes;
}

std::vector<Change> WorldModel::health(const std::map<std::string, bool>& operating)
{
  std::vector<Change> changes;
  for (const auto& kv : operating)
  {
    const auto it = health_.find(kv.first);
    if (it != health_.end() && it->second && !kv.second)
      changes.push_back(Change{ Change::FAIL, kv.first, "", 0.0, 0.0, 0.0 });
    health_[kv.first] = kv.second;
  }
  return changes;
}

std::vector<Change> WorldModel::health(const std::map<std::string, bool>& operating,
                                       const CompartmentAt& compartment_at, double stamp)
{
  compartment_at_ = compartment_at;
  for (const auto& kv : operating)
  {
    const auto it = health_.find(kv.first);
    const bool was = it != health_.end() && it->second;
    health_[kv.first] = kv.second;
    if (kv.second)
    {
      suspects_.erase(kv.first);
      just_installed_.erase(kv.first);
      continue;
    }
    if (!was)
      continue;
    for (const auto& o : objects_)
      if (!o.second.held && compartment_at(o.second.x, o.second.y) == kv.first)
      {
        suspects_[kv.first] = Suspect{ o.first, 0, stamp };
        break;
      }
  }
  return {};
}

std::vector<Change> WorldModel::full(double wx, double wy, double wtheta, const CompartmentAt& compartment_at) const
{
  std::vector<Change> changes{ Change{ Change::ADD, "workcell", "workcell", wx, wy, wtheta } };
  std::set<std::string> holding;
  for (const auto& kv : objects_)
  {
    changes.push_back(Change{ Change::ADD, kv.first, kv.second.type, kv.second.x, kv.second.y, kv.second.theta });
    if (compartment_at && !kv.second.held)  // a held object left its compartment
      holding.insert(compartment_at(kv.second.x, kv.second.y));
  }
  for (const auto& kv : health_)
  {
    // a suspect is no Fail yet; nor is a component the arm has just put in whose compartment has not
    // said it operates yet (the breadboard's flag comes a moment after the part is in)
    const auto fresh = just_installed_.find(kv.first);
    const bool just_in = fresh != just_installed_.end() && objects_.count(fresh->second) &&
                         !objects_.at(fresh->second).held && compartment_at &&
                         compartment_at(objects_.at(fresh->second).x, objects_.at(fresh->second).y) == kv.first;
    if (!kv.second && holding.count(kv.first) && !suspects_.count(kv.first) && !just_in)
      changes.push_back(Change{ Change::FAIL, kv.first, "", 0.0, 0.0, 0.0 });
  }
  return changes;
}

void WorldModel::restore(const Saved& s)
{
  objects_ = s.objects;
  for (auto& kv : objects_)
  {
    kv.second.missed = 0;
    kv.second.covered = 0;
  }
  counters_ = s.counters;
  candidates_.clear();
  suspects_.clear();
  ++revision_;
}

void WorldModel::setHeld(const std::string& id)
{
  ++revision_;
  for (auto& kv : objects_)
  {
    kv.second.held = kv.first == id;
    if (kv.second.held)
      kv.second.under.clear();   // taken off what it rested on
  }
}

Change WorldModel::placed(const std::string& id, double x, double y, double theta)
{
  const auto it = objects_.find(id);
  if (it == objects_.end())
    return Change{ Change::DELETE, "", "", 0.0, 0.0, 0.0 };
  ++revision_;
  it->second.held = false;
  it->second.under.clear();
  it->second.x = x;
  it->second.y = y;
  it->second.theta = theta;
  it->second.missed = 0;
  it->second.samples = 1;
  if (compartment_at_)
  {
    const std::string c = compartment_at_(x, y);
    if (!c.empty())
      just_installed_[c] = id;
  }
  return Change{ Change::MOVE, id, "", x, y, theta };
}

}  // namespace tlrps_control
