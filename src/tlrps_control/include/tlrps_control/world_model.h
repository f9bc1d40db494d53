// TLRPS's world model (no ROS), fed by the vision system's workspace descriptions (paper, 3.1:
// "image processing software interprets the workspace description on each cycle and modifies the
// world model accordingly, generating CSR update messages").
//
// Detections are associated with known objects of the same type, nearest first within a gate; an
// associated object that moved more than the Move threshold yields a Move. A detection nobody
// explains becomes an object (a new id, <type>-<k>, never reused) after add_frames consecutive frames;
// between Moves the pose of an object at rest is the mean of its latest refine_frames detections, not
// the one it was added with (a detection's noise would stay in it for as long as it lies there), and
// nothing is reported for it: the detections are refined only while none of the object is under the arm;
// an object nobody sees is deleted after delete_frames frames, unless it is held or hidden (any of its
// outline under the arm, in any pose the arm had from a little before the picture was taken until it
// arrived); nothing is added where the arm is (partly hidden, or carried in the hand). A detection of
// another type right on a known object is that object misread, unless it stays so for stack_frames:
// then it is a part put on top of it (the camera sees only the top one), added as resting on it, and
// the one below is kept, hidden, until the top one is taken off (or deleted, if it is not seen then).
//
// A Fail is a component that stopped working where it is: when a compartment's health goes from
// operating to not, and the world model still places a component there (not in the hand), the Fail
// follows once the camera has seen it there in fail_frames more frames. A component the arm lifts
// out, or one a person takes away or moves out, also clears the flag: it is a Move or a Delete, never
// a Fail. (Without the workcell's geometry, health() cannot tell, and the Fail is immediate.)
#pragma once

#include <workcell_lcm/workspace.h>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tlrps_control
{
/** @brief One detection of a frame (table frame, degrees): the vision system's own type, decoded
 *  straight from LCM. */
using Detection = workcell_lcm::Detection;

/** @brief One change of an update, as in workcell_msgs/ObjectChange. */
struct Change
{
  enum Kind
  {
    ADD = 0,
    MOVE = 1,
    DELETE = 2,
    FAIL = 3
  };
  Kind kind;
  std::string object;
  std::string type;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/** @brief An object the world model believes in. */
struct WorldObject
{
  std::string id;
  std::string type;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  int missed = 0;       // consecutive frames without a detection
  bool held = false;
  std::string under;    // the object it was seen put on (a stack, see WorldModelParams::stack_frames); "" none
  int covered = 0;      // consecutive frames in which only another type was seen right on it
  int blob = 0;         // consecutive frames in which only a blob the camera could not name was seen where
                        // it is, none of it under the arm (see WorldModelParams::blob_frames)
  int samples = 1;      // detections its pose is the mean of since it was added or last moved (at most
                        // WorldModelParams::refine_frames)
};

/** @brief Parameters of the world model, with their defaults. */
struct WorldModelParams
{
  double gate = 0.03;            // m: a detection farther than this from an object is not that object
  double move_threshold = 0.004; // m: smaller displacements are measurement noise, not a Move
  double move_threshold_deg = 5.0;
  int add_frames = 3;            // consecutive frames before a new object is added
  // an object's pose between Moves: the running mean of up to this many of its latest detections, each
  // within the Move thresholds and taken with none of the object under the arm (0: the detection it
  // was added or moved with, kept). A triangle in its tight compartment (3 mm a side for the fingers)
  // added 1.2 mm off by truth_vision's noise (0.5 mm) was refused "would touch bin" for the rest of a
  // run (busy, predictive, seed 2, session 20: 24 UNREACHABLE_OBJECT, the compartment down from 306 s)
  int refine_frames = 30;
  int delete_frames = 8;         // consecutive frames unseen before an object is deleted (an "unknown" blob
                                 // where it is counts as seen)
  double min_confidence = 0.5;   // detections below are ignored ("unknown" always is)
  double min_separation = 0.015; // m: a detection of another type this near a known object is that object
  int fail_frames = 3;           // frames that must still see a component in its compartment after the
                                 // compartment stopped operating, before that is a Fail
  // a part put on top of another (a person put it down there; the overhead camera sees only the top
  // one): once only another type has been seen right on a known object (within min_separation) in
  // this many consecutive frames (a misread lasts a frame or two), that is a new object resting on it:
  // it is added (WorldObject::under), the one below kept, hidden, until the top one is taken off
  int stack_frames = 20;
  // a known object seen, none of it under the arm, only as a blob the camera cannot name (an "unknown"
  // detection within gate) in this many consecutive frames: something it cannot name lies on or against
  // it (a box a person put on a spare cylinder is one blob from above; default, seed 2, 100 and 130 x:
  // every put-in of the spare ran into the box). It is kept (obscured()), and TLRPS does not reach for
  // it (UNREACHABLE_OBJECT) until it is seen by name again. A misread, or the arm's edge on it, lasts a
  // frame or two (0: off)
  int blob_frames = 5;
  // per type: degrees after which its outline repeats (box 180, triangle 120, cylinder 0 = any);
  // a type not listed repeats only after a full turn
  std::map<std::string, double> symmetry;
  // per type: m from its centre to the farthest point of its outline. An object is not deleted while
  // the arm hides any of it (a partly hidden object is often not found at all), only its centre for
  // an addition
  std::map<std::string, double> radius;
};

/** @brief A disc on the table where the camera cannot see (the arm from above), table frame. */
struct Occluder
{
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

class WorldModel
{
public:
  explicit WorldModel(const WorldModelParams& params = WorldModelParams());

  /** @brief Interpret one frame; occluders are the places hidden from the camera in it (nothing there
   *  is deleted), add_occluders, if given, where the arm was when it was taken (nothing there is added;
   *  else occluders). taken: the picture's instant (s; < 0 unknown): a picture taken before a
   *  compartment stopped operating does not count toward its Fail (far faster than real time the
   *  pictures that arrive next were taken seconds of plant time earlier, before a person took the
   *  component away). Returns the changes (empty when nothing changed). */
  std::vector<Change> update(const std::vector<Detection>& detections, const std::vector<Occluder>& occluders,
                             const std::vector<Occluder>* add_occluders = nullptr, double taken = -1.0);

  /** @brief The compartment holding a table point ("" for none): the workcell's geometry, which the
   *  world model does not know. */
  using CompartmentAt = std::function<std::string(double x, double y)>;

  /** @brief Compartment health (id -> operating) without the workcell's geometry: a Fail at once for
   *  each compartment that went from operating to not. */
  std::vector<Change> health(const std::map<std::string, bool>& operating);
  /** @brief Compartment health with the workcell's geometry: a compartment that went from operating to
   *  not and still holds a component (not the held one) is a suspect; update() gives its Fail once
   *  the component has been seen there in fail_frames frames, and drops the suspect if the component
   *  leaves, is held or is deleted, or the compartment operates again. stamp: when the flags were
   *  read (s; < 0 unknown). Returns no change itself. */
  std::vector<Change> health(const std::map<std::string, bool>& operating, const CompartmentAt& compartment_at,
                             double stamp = -1.0);

  /** @brief The full update: the workcell, every object as an Add, then a Fail for each compartment that
   *  is not operating and holds an object (so that a subscriber starting afresh knows what is broken). */
  std::vector<Change> full(double workcell_x, double workcell_y, double workcell_theta,
                           const CompartmentAt& compartment_at = nullptr) const;

  /** @brief Where parts are taken away (the scrap area, which whoever brings spares empties): an object
   *  missing from there was taken, not moved, and a new one of its type seen elsewhere is new (busy: a
   *  spare delivered as the failed part of its type was collected became that failed part, and CSR
   *  put it into the scrap area). None given: an object missing anywhere may have been moved. */
  using TakenAway = std::function<bool(double x, double y)>;
  void setTakenAway(const TakenAway& taken_away)
  {
    taken_away_ = taken_away;
  }

  /** @brief The executor tells the world model what the arm holds ("" for nothing). */
  void setHeld(const std::string& id);
  /** @brief The executor put the held object down at a known pose: the Move that tells the others
   *  (an empty change, kind DELETE with no object, if the id is unknown). */
  Change placed(const std::string& id, double x, double y, double theta);

  /** @brief Increases whenever the objects change (poses, adds, deletes, held): a cheap staleness test. */
  unsigned long revision() const
  {
    return revision_;
  }

  /** @brief Increases whenever the mean of an object's detections moves its pose (refine_frames): no
   *  change to report, and no revision, but a new command is planned with it. */
  unsigned long refined() const
  {
    return refined_;
  }

  /** @brief What a restarted TLRPS needs to keep its ids: the objects and the id counters per type. */
  struct Saved
  {
    std::map<std::string, WorldObject> objects;
    std::map<std::string, int> counters;
  };
  Saved saved() const
  {
    return Saved{ objects_, counters_ };
  }
  /** @brief Start from what a previous TLRPS knew (its ids stay; new objects continue its numbering). */
  void restore(const Saved& s);

  /** @brief The objects that the last update() found missing (not seen, not hidden) for the first time. */
  const std::vector<std::string>& newlyMissed() const
  {
    return newly_missed_;
  }

  const std::map<std::string, WorldObject>& objects() const
  {
    return objects_;
  }
  const WorldObject* find(const std::string& id) const;
  /** @brief Whether object id has been seen only as a blob the camera cannot name in the last
   *  blob_frames frames (something on or against it; WorldModelParams::blob_frames). */
  bool obscured(const std::string& id) const;
  const WorldModelParams& params() const
  {
    return params_;
  }
  /** @brief Whether an object (not in the hand) rests on id. */
  bool carries(const std::string& id) const;

private:
  struct Candidate
  {
    std::string type;
    double x, y, theta;
    int frames;
  };
  double period(const std::string& type) const;
  static bool hidden(double x, double y, const std::vector<Occluder>& occ, double margin = 0.0);

  WorldModelParams params_;
  std::map<std::string, WorldObject> objects_;
  std::map<std::string, int> counters_;
  std::vector<Candidate> candidates_;
  struct Suspect
  {
    std::string object;  // the component in the compartment when it stopped operating
    int seen = 0;        // frames that saw it there since
    double since = -1.0; // when the compartment was seen not operating (< 0: unknown)
  };
  std::map<std::string, bool> health_;
  std::map<std::string, Suspect> suspects_;
  std::map<std::string, std::string> just_installed_;  // compartment -> what the arm put in, until it operates  // compartment -> its component, not yet a Fail
  CompartmentAt compartment_at_;
  TakenAway taken_away_;
  unsigned long revision_ = 0;
  unsigned long refined_ = 0;
  std::vector<std::string> newly_missed_;
};

}  // namespace tlrps_control
