#pragma once
// One DE-to-surface coupling (*DEFINE_DE_TO_SURFACE_COUPLING): the coupled
// spheres of the DEM against the segments (shell, membrane and rigid-part
// quads and triangles) of FE parts. Each step it finds, per sphere, one
// contact per smooth surface patch (the nearest of the segments that share a
// point or a plane), applies the DE contact law with the coupling's friction,
// rolling friction, damping and belt velocity, and puts the reaction on the
// segment's nodes through the shape functions at the contact point, so the
// forces and moments on spheres and structure are equal and opposite.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/core/contact_model.hpp"
#include "demfem/core/measure.hpp"
#include "demfem/core/overlaps.hpp"
#include "demfem/core/simulation.hpp"
#include "demfem/coupling/broad_phase.hpp"
#include "demfem/coupling/convex_shape.hpp"
#include "demfem/coupling/definition.hpp"
#include "demfem/coupling/segment_geometry.hpp"
#include "demfem/fem/structure.hpp"

namespace demfem::coupling {

// The resultant of the contact forces the spheres put on one surface part
// (rcforc.csv).
struct SurfaceForce {
  int64_t part_id = 0;
  Vec3 force;
};

class DeSurfaceCoupling {
 public:
  // Builds the segment list of the surface parts and the per-part contact
  // constants; asks the DEM to integrate rotations when the coupling has
  // friction. Throws demfem::Error naming the part or sphere on bad input.
  DeSurfaceCoupling(CouplingDefinition def, Simulation& dem, const fem::Structure& fem,
                    BroadPhaseKind broad_phase = BroadPhaseKind::FclTree);
  ~DeSurfaceCoupling();
  DeSurfaceCoupling(DeSurfaceCoupling&&) noexcept;
  DeSurfaceCoupling& operator=(DeSurfaceCoupling&&) noexcept;

  // Adds the contact forces of the current state (positions at t, the
  // velocities both sides hold) to the spheres' forces and torques and to the
  // FE nodes' external forces and moments. Call after both sides have
  // computed their own forces for t (Simulation::step, Structure::step) and
  // before the next step. Never throws.
  Status add_forces(Simulation& dem, fem::Structure& fem);

  // Counts the first half step of the work of the last call's forces (and
  // of the belt's), with the velocities of the FE step they drove (dt): once
  // per FE step, before anything places surface nodes. add_forces calls it
  // too; the World calls it earlier, before the host surfaces are placed.
  void count_first_half_work(const fem::Structure& fem, double dt);

  int64_t contacts() const { return contacts_; }  // sphere-patch contacts in the last call
  // The deepest contact of the last call, by overlap / the sphere's radius
  // (id_j: the FE part's id; ratio 0 when none), and how many were deeper
  // than `deep_fraction` of the radius (set_deep_fraction; default PENTOL's 1 %).
  const Overlap& deepest() const { return deepest_; }
  int64_t deep_contacts() const { return deep_contacts_; }
  void set_deep_fraction(double f) { deep_fraction_ = f; }
  int64_t searches() const { return searches_; }  // broad-phase searches of every sphere so far
  // Spheres looked up again on their own (their bound past half the margin)
  // between those searches, so far.
  int64_t requeries() const { return requeries_; }
  size_t candidates() const { return cand_.pairs(); }
  const std::vector<SurfaceForce>& surface_forces() const { return part_force_; }
  // The contacts of the last call as the spheres feel them (the force on
  // the sphere, the contact point less its centre): for measurements.
  const std::vector<PointContact>& point_contacts() const { return point_contacts_; }
  // Whether the calls from now on keep point_contacts() (default: yes). A
  // World that measures only at its output times turns it off between them.
  void record_point_contacts(bool on) { record_points_ = on; }
  // For the World's energy balance: the elastic energy of the contacts'
  // springs in the last call; the work the contact forces have done on the
  // structure since the start (both half steps of each force, as the
  // structure counts it in its external work); the work the belt's
  // transport velocity has done on the spheres.
  double elastic_energy() const { return elastic_energy_; }
  double work_on_surface() const { return work_on_surface_; }
  double belt_work() const { return belt_work_; }
  const CouplingDefinition& definition() const { return def_; }
  const std::string& last_error() const { return error_; }

  // The largest step at which the contact springs and dashpots stay stable
  // on the lightest free surface node (the explicit limit of a damped
  // oscillator, 2 (sqrt(1 + z^2) - z) / omega, halved for a node that
  // several spheres press at once, times TSSFAC); infinite on a rigid or fixed
  // surface. The Hertz spring is taken at an overlap of 5 % of the radius.
  double stable_time_step(const Simulation& dem) const;

  // A host that places surface nodes itself (not by x += dt v) tells the
  // search how far they went, so the early search still sees them.
  void note_surface_motion(double distance) {
    moved_nodes_ += distance;
    moved_everywhere_ += distance;
  }
  // The same for the spheres' surfaces when their radii grew (by at most
  // `distance`).
  void note_sphere_growth(double distance) {
    moved_spheres_ += distance;
    moved_everywhere_ += distance;
  }

  // The margin the spheres' boxes are inflated by (a Verlet skin).
  double margin() const { return margin_; }

  // The run state (base/state_archive.hpp): the coupled spheres as last
  // listed, the candidates with their clearances and the displacement
  // bounds since the last search (so the restarted run searches on the same
  // steps), the last search's segment boxes, the contact histories, the
  // last call's reactions (the first half step of their work is counted
  // after the next FE step), forces and contacts (for servos and
  // measurements), and the energy accumulators.
  template <class A>
  void archive(A& a) {
    a("coupled", coupled_);
    a("seen_layout", seen_layout_);
    a("candidates/start", cand_.start);
    a("candidates/segment", cand_.segment);
    a("candidates/clearance", cand_clear_);
    a("sphere_moved", sphere_moved_);
    a("segment_moved", seg_moved_);
    a("moved_everywhere", moved_everywhere_);
    a("moved_spheres", moved_spheres_);
    a("moved_nodes", moved_nodes_);
    archive_member(a, "boxes/lo", boxes_, &Box::lo);
    archive_member(a, "boxes/hi", boxes_, &Box::hi);
    a("margin", margin_);
    a("steps_since_search", steps_since_search_);
    a("searches", searches_);
    a("requeries", requeries_);
    archive_member(a, "history/k", history_, &History::k);
    archive_member(a, "history/id", history_, &History::id);
    archive_member(a, "history/normal", history_, &History::normal);
    archive_member(a, "history/shear", history_, &History::shear);
    archive_member(a, "history/roll", history_, &History::roll);
    archive_member(a, "history/vn", history_, &History::vn);
    a("contacts", contacts_);
    archive_member(a, "reactions/node", reactions_, &Reaction::node);
    archive_member(a, "reactions/weight", reactions_, &Reaction::weight);
    archive_member(a, "reactions/nodes", reactions_, &Reaction::nodes);
    archive_member(a, "reactions/force", reactions_, &Reaction::force);
    archive_member(a, "reactions/moment", reactions_, &Reaction::moment);
    a("reactions_fem_step", reactions_fem_step_);
    archive_member(a, "point_contacts/sphere", point_contacts_, &PointContact::sphere);
    archive_member(a, "point_contacts/force", point_contacts_, &PointContact::force);
    archive_member(a, "point_contacts/arm", point_contacts_, &PointContact::arm);
    archive_member(a, "surface_forces", part_force_, &SurfaceForce::force);
    a("elastic_energy", elastic_energy_);
    a("work_on_surface", work_on_surface_);
    a("belt_work", belt_work_);
    a("belt_power", belt_power_);
    a("deepest/sphere", deepest_.id_i);
    a("deepest/part", deepest_.id_j);
    a("deepest/depth", deepest_.depth);
    a("deepest/ratio", deepest_.ratio);
    a("deep_contacts", deep_contacts_);
  }
  // After a checkpoint was read: the broad phase gets the last search's
  // boxes back (spheres injected before the next search are looked up
  // against them, as in the run that wrote it); the spheres with
  // candidates follow from them, the scratch takes the coupled count.
  void restored();

 private:
  struct History {
    uint32_t k;  // the sphere's position in coupled_ (rekeyed when the DEM reorders)
    int64_t id;  // sphere id
    Vec3 normal;
    Vec3 shear, roll;
    double vn;  // normal velocity (the dashpot's, law/dashpot_step.hpp)
  };
  using HistoryIt = std::vector<History>::const_iterator;
  // One contact seen from the surface: normal (toward the sphere), overlap,
  // centre-to-surface distance, the surface's velocity at the point, its
  // inverse mass there, its FE part.
  struct ContactKinematics {
    Vec3 n;
    double overlap, lever;
    Vec3 v_surface;
    double inv_mass_surface;
    int32_t fem_part;
  };
  struct ContactResult {
    Vec3 force, t_roll;       // on the sphere (t_roll: its rolling resistance)
    Vec3 shear, roll;         // the springs after the step
    double vn = 0.0;          // the normal velocity of this step
    double energy = 0.0;      // in the springs
    double belt_power = 0.0;  // force . the belt's tangential velocity
  };
  // What one call works on (add_forces' views of both sides).
  struct Step {
    Particles& p;
    fem::Structure& fem;
    double t, dt;
    Vec3 belt;           // the belt's transport velocity at t
    double power = 0.0;  // of the forces put on the structure, for its energy balance
    double belt_power = 0.0;
  };
  // The reaction of one contact on the FE nodes, kept to the next call for
  // the first half step of its work (with the velocities of the step
  // after): on node[c], c < nodes, the force -weight[c] force and the
  // moment weight[c] moment (a segment's 3 or 4 nodes by the contact
  // point's weights; a rigid shape's one node, weight 1). One record per
  // contact, not per node: the forces are shared.
  struct Reaction {
    uint32_t node[4];
    double weight[4];
    uint32_t nodes;
    Vec3 force, moment;
  };
  // The candidates of this step: carried over a reorder, searched again
  // when the bounds say so. Never throws (a bad_alloc is a status).
  Status update_candidates(Simulation& dem, const fem::Structure& fem);
  // The closest points of sphere k's candidate segments within reach, into
  // scratch_ / scratch_seg_, with order_ nearest first; false if none.
  bool closest_candidates(size_t k, const Vec3& xc, double r, const std::vector<Vec3>& xn);
  // The contacts of the segments and of the rigid shapes, by normal law.
  template <NormalLaw L>
  void segment_contacts(Step& s);
  template <NormalLaw L>
  void shape_contacts(Step& s);
  // The contact law through the pair's ContactModel: adds the force and
  // torques to sphere i and returns them.
  template <NormalLaw L>
  ContactResult contact_law(Particles& p, uint32_t i, const ContactKinematics& k, const Vec3& belt, double dt,
                            HistoryIt h0, HistoryIt h1) const;
  // The old contacts of coupled sphere k: [h0, h1) of history_. The calls
  // of one pass ask in ascending k: `cursor` (0 at the pass's start) walks
  // history_ once.
  std::pair<HistoryIt, HistoryIt> history_of(uint32_t k, size_t& cursor) const;
  // After a reorder: each history entry's k from its sphere's id (entries of
  // spheres no longer coupled are dropped), history_ sorted by k again.
  void rekey_history(const Particles& p);
  void search(const Particles& p, const fem::Structure& fem);
  void refresh_coupled(const Particles& p);
  // After a reorder, removal or injection: carries the candidates over to
  // the new local indices and searches only for the spheres that are new.
  void remap_candidates(const Particles& p, const fem::Structure& fem, const std::vector<uint32_t>& map,
                        size_t old_size);
  // Looks up the spheres of fresh_ (centre_ and radius_ current) against
  // the last search's boxes and puts their pruned candidates in their rows;
  // their displacement bounds start again. Lists the active spheres again
  // when the rows changed here or before (`rows_changed`).
  void query_fresh(const fem::Structure& fem, bool rows_changed);
  // Between searches: looks up again each sphere whose own bound passed
  // half the margin.
  void requery_moved(const Particles& p, const fem::Structure& fem);
  // The gap between coupled sphere k (centre_ and radius_ current) and
  // segment sg: the exact distance less the contact reach (radius + half
  // thickness); negative when they touch.
  double gap(size_t k, uint32_t sg, const std::vector<Vec3>& x) const;
  // Adds this step's motion to each sphere's and each segment's own
  // displacement bound (the segments' unless `surface_still`: no node moved).
  void add_local_motion(const Particles& p, const fem::Structure& fem, double dt, bool surface_still);
  bool coupled(const Particles& p, size_t i) const;  // by its part or its id

  CouplingDefinition def_;
  std::unique_ptr<BroadPhase> broad_;
  // Segments, [s]: FE node indices (n3 == n4: a triangle), the part (index
  // into the FE model's parts), half the contact thickness SFT t / 2.
  std::vector<std::array<int32_t, 4>> seg_node_;
  std::vector<int32_t> seg_part_;
  std::vector<double> seg_half_t_;
  std::vector<uint32_t> surface_nodes_;   // FE nodes of the segments and shapes, ascending
  std::vector<double> node_inv_mass_;     // [FE nodes] Structure::free_inverse_mass
  std::vector<double> contact_inv_mass_;  // [FE nodes] Structure::contact_inverse_mass (the stable step)
  // Rigid shapes (*DEMFEM_RIGID_SHAPE) of the surface parts, tested against
  // every coupled sphere within their bounding radius each step.
  struct ShapeRef {
    int32_t part;
    size_t body;        // index into Structure::rigid_bodies()
    size_t node;        // a node of the body: the reaction goes to the body through it
    ConvexShape shape;  // dimensions; the pose is set every step
    Vec3 offset;        // centre - the body's centre, at t = 0
    Vec3 ex, ey, ez;    // local axes at t = 0
    double bound;       // bounding radius
  };
  std::vector<ShapeRef> shapes_;
  std::vector<int32_t> surface_of_part_;  // [FE parts] index into part_force_, -1: not a surface part
  std::vector<SurfaceForce> part_force_;
  // The contact model of each (sphere part, FE part): the spheres' DE law
  // with the coupling's FRICS, FRICD, DAMP and SFP.
  NormalLaw law_ = NormalLaw::Linear;
  std::vector<ContactModel> models_;  // [dem parts * fem parts]
  ContactOptions options_;            // tangential: FRICS > 0; rolling: FRICD > 0
  std::vector<double> bulk_;          // [dem parts] bulk modulus (linear law: k r NORMK)
  double normk_ = 0.01;               // NORMK x SFP
  // Coupled spheres by local index (refreshed when the DEM reorders them).
  std::vector<uint32_t> coupled_;  // local indices, ascending
  int64_t seen_layout_ = -1;
  // Broad phase state.
  Candidates cand_;  // by position in coupled_
  // [pairs of cand_] the sum of its sphere's and its segment's displacement
  // bounds below which candidate c cannot be within reach (those bounds at
  // its last exact distance plus its gap then): the steps between searches
  // test only the candidates that may touch; most of a quasi-static run's
  // candidates are skipped without a look at their nodes. The bounds are
  // each sphere's and each segment's own, not the fastest one's: a rattler
  // or a jittering node elsewhere does not wake every candidate.
  std::vector<double> cand_clear_;
  std::vector<uint32_t> active_;      // positions in coupled_ with candidates, ascending
  std::vector<uint32_t> visit_;       // scratch: the active spheres a step looks at, ascending
  std::vector<double> sphere_moved_;  // [coupled] sum of dt |v| since the sphere was last looked up
  // [coupled] the least clearance of the sphere's candidates when it was
  // last looked at (-inf: look again): while its motion and the surface's
  // stay under it, every candidate is still clear and the step skips the
  // sphere without reading it. Derived: reset, not saved.
  std::vector<double> sphere_clear_;
  std::vector<double> seg_moved_;   // [segments] sum of dt max |v| of its nodes since the last search
  std::vector<double> node_speed_;  // scratch [FE nodes]: |v| of the surface nodes
  // Every surface node at rest this step (no velocity, no spin: a fixed or
  // anchored surface): the contacts skip the surface's velocity at the
  // point and the power of the reactions, both exactly zero. Every surface
  // node infinitely heavy (rigid or fixed): they skip its inverse mass at
  // the point, zero too. Derived each step / from the model: not saved.
  bool surface_still_ = false;
  bool surface_heavy_ = false;
  // Every surface node anchored (Structure::node_anchored): the surface never
  // moves, its reactions never do work, and none is kept for the next call.
  bool surface_anchored_ = false;
  // Displacements every sphere or segment may have made since the last search
  // besides its velocity's (host-placed nodes, grown radii).
  double moved_everywhere_ = 0.0;
  std::vector<Box> boxes_;
  std::vector<Vec3> centre_;  // scratch [coupled]
  std::vector<double> radius_;
  double margin_ = 0.0;
  // What every sphere's surface may have moved since the last search beside
  // its velocity's (grown radii), and the fastest surface node's
  // displacement: their sum past half the margin, a search.
  double moved_spheres_ = 0.0, moved_nodes_ = 0.0;
  // Fills active_ from cand_.
  void list_active();
  int64_t steps_since_search_ = 0;
  int64_t searches_ = 0;
  int64_t requeries_ = 0;
  // Contact history, sorted by k; rebuilt every call (old/new swap).
  std::vector<History> history_, next_history_;
  std::vector<std::pair<int64_t, uint32_t>> id_to_k_;  // scratch of rekey_history
  std::vector<ClosestPoint> scratch_;                  // per sphere: the candidates' closest points
  std::vector<uint32_t> scratch_seg_;
  std::vector<uint32_t> order_, accepted_;
  std::vector<uint32_t> old_coupled_, fresh_;  // scratch of remap_candidates and query_fresh
  Candidates staged_;                          // scratch of query_fresh: the fresh spheres' pruned rows
  std::vector<double> staged_clear_;
  std::vector<Vec3> fresh_centre_;
  std::vector<double> fresh_radius_;
  Candidates remapped_, fresh_cand_;
  std::vector<double> remapped_clear_, remapped_moved_;
  int64_t contacts_ = 0;
  std::vector<Reaction> reactions_;  // of the last call
  std::vector<PointContact> point_contacts_;
  bool record_points_ = true;
  int64_t reactions_fem_step_ = -1;  // Structure::steps() at the last call
  double elastic_energy_ = 0.0, work_on_surface_ = 0.0, belt_work_ = 0.0, belt_power_ = 0.0;
  Overlap deepest_;
  int64_t deep_contacts_ = 0;
  double deep_fraction_ = 0.01;
  // Records a contact's overlap for deepest() (a compare per contact).
  void note_overlap(int64_t sphere, int32_t fem_part, double overlap, double r);
  std::string error_;
};

}  // namespace demfem::coupling
