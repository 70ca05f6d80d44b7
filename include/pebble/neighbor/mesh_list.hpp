#pragma once
// Candidates of one triangle-mesh wall: the elements within the skin of the mesh at the last
// build, ascending, each with the triangles within its reach (found through the mesh's grid)
// and a few contact slots. A slot holds one contact's history and the normal it had, so that a
// contact that slides from one triangle onto the next keeps its history (it is matched by its
// normal, which moves continuously across a flat or convex region), while the contacts of a
// concave corner keep one slot each. The slots are carried across rebuilds by element.
#include <pebble/core/index_range.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/neighbor/candidate_order.hpp>
#include <pebble/neighbor/carry_history.hpp>
#include <pebble/wall/mesh.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace pebble::neighbor {

template <class History>
class mesh_list {
 public:
  /// Contacts one element can have with one mesh at once (a sphere in a box's corner has 3).
  static constexpr std::size_t slot_count = 4;

  struct contact_slot {
    History history{};
    vec3 normal =
        vec3::Zero();  ///< the contact's normal in the last evaluation, towards the element
    vec3 force = vec3::Zero();   ///< its force on the wall in the last committed evaluation [N]
    std::uint32_t triangle = 0;  ///< the triangle it was found on
    bool active = false;
  };
  using slot_array = std::array<contact_slot, slot_count>;

  void build(const wall::mesh& mesh, const std::vector<vec3>& positions,
             const std::vector<double>& radii, double skin) {
    const wall::mesh_geometry& g = *mesh.geometry;
    old_elements_.swap(elements_);
    old_slots_.swap(slots_);
    elements_.clear();
    starts_.assign(1, 0);
    triangles_.clear();
    seen_.assign(g.triangles(), 0);
    for (std::uint32_t e = 0; e < positions.size(); ++e) {
      const vec3 local = mesh.to_mesh(positions[e]);
      const double reach = radii[e] + skin;
      const std::uint32_t mark = e + 1;
      const std::size_t before = triangles_.size();
      g.near(local, reach, [&](std::uint32_t t) {
        if (seen_[t] == mark) return;  // listed in several cells
        seen_[t] = mark;
        if (!g.box_within(t, local, reach)) return;
        const auto& c = g.corners(t);
        if ((local - wall::nearest_on_triangle(local, c[0], c[1], c[2]).point).squaredNorm() <
            reach * reach)
          triangles_.push_back(t);
      });
      if (triangles_.size() > before) {
        elements_.push_back(e);
        starts_.push_back(static_cast<std::uint32_t>(triangles_.size()));
      }
    }
    slots_.resize(elements_.size());
    carry_history(old_elements_.data(), old_slots_.data(), old_elements_.size(), elements_.data(),
                  slots_.data(), elements_.size());
  }

  /// Renumbers the elements: element e becomes new_of_old[e], keeping each candidate's
  /// triangles and slots, in ascending order again.
  void renumber(const std::vector<std::uint32_t>& new_of_old) {
    const std::vector<std::uint32_t> order = renumbered_order(elements_, new_of_old);
    std::vector<std::uint32_t> elements(order.size()), starts(1, 0), triangles;
    std::vector<slot_array> kept(order.size());
    triangles.reserve(triangles_.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      elements[k] = new_of_old[elements_[order[k]]];
      kept[k] = slots_[order[k]];
      triangles.insert(triangles.end(), triangles_.begin() + starts_[order[k]],
                       triangles_.begin() + starts_[order[k] + 1]);
      starts.push_back(static_cast<std::uint32_t>(triangles.size()));
    }
    elements_.swap(elements);
    starts_.swap(starts);
    triangles_.swap(triangles);
    slots_.swap(kept);
  }

  /// No candidates and no contacts (the wall was disabled).
  void clear() noexcept {
    elements_.clear();
    starts_.assign(1, 0);
    triangles_.clear();
    slots_.clear();
  }

  /// Writes or reads the candidates, their triangles and contact slots (checkpoints:
  /// core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(elements_, starts_, triangles_, slots_);
    a.require(starts_.size() == elements_.size() + 1 && slots_.size() == elements_.size() &&
                  starts_.front() == 0 && starts_.back() == triangles_.size() &&
                  std::is_sorted(starts_.begin(), starts_.end()),
              "a mesh's candidate lists do not fit together");
  }
  /// Whether every candidate names an element below `elements`.
  bool names_elements_below(std::size_t elements) const noexcept {
    return std::all_of(elements_.begin(), elements_.end(),
                       [&](std::uint32_t e) { return e < elements; });
  }

  std::size_t size() const noexcept { return elements_.size(); }
  /// The candidates whose elements lie in `elements` (a range of element indices).
  index_range within(index_range elements) const noexcept {
    return candidates_within(elements_, elements);
  }
  std::uint32_t element(std::size_t k) const noexcept { return elements_[k]; }
  /// Candidate k's triangles: [first, last) into triangle().
  index_range triangles(std::size_t k) const noexcept { return {starts_[k], starts_[k + 1]}; }
  std::uint32_t triangle(std::size_t s) const noexcept { return triangles_[s]; }
  slot_array& slots(std::size_t k) noexcept { return slots_[k]; }
  const slot_array& slots(std::size_t k) const noexcept { return slots_[k]; }

  /// Which slot one of this evaluation's contacts takes, and whether it is a new contact.
  struct slot_choice {
    std::size_t slot;
    bool fresh;
  };
  /// Matches candidate k's `count` contacts of this evaluation, with unit normals `normal`, to
  /// its slots: each takes the active slot whose last normal is nearest to its own within 45
  /// degrees (the same contact, moved on), else a free slot as a new contact. released(q) is
  /// called for each active slot that no contact took (its contact has ended). Changes no slot.
  template <std::size_t N, class Released>
  void match(std::size_t k, const std::array<vec3, N>& normal, std::size_t count,
             std::array<slot_choice, N>& choice, Released&& released) const {
    static_assert(N <= slot_count);
    const slot_array& slot = slots_[k];
    std::array<bool, slot_count> used{};
    for (std::size_t i = 0; i < count; ++i) {
      choice[i] = {slot_count, true};
      double nearest = 0.7071;  // cos 45 degrees
      for (std::size_t q = 0; q < slot_count; ++q)
        if (slot[q].active && !used[q] && normal[i].dot(slot[q].normal) > nearest) {
          nearest = normal[i].dot(slot[q].normal);
          choice[i] = {q, false};
        }
      if (!choice[i].fresh) used[choice[i].slot] = true;
    }
    for (std::size_t q = 0; q < slot_count; ++q)
      if (slot[q].active && !used[q]) released(q);
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t q = 0; q < slot_count && choice[i].slot == slot_count; ++q)
        if (!used[q]) {
          choice[i].slot = q;
          used[q] = true;
        }
  }

  /// Adds each active contact's force on the wall to its triangle's entry of `out` (sized to
  /// the mesh's triangles).
  void add_triangle_forces(std::vector<vec3>& out) const {
    for (const slot_array& s : slots_)
      for (const contact_slot& c : s)
        if (c.active) out[c.triangle] += c.force;
  }

 private:
  std::vector<std::uint32_t> elements_, old_elements_;
  std::vector<std::uint32_t> starts_{0}, triangles_;
  std::vector<slot_array> slots_, old_slots_;
  std::vector<std::uint32_t> seen_;  ///< per triangle: 1 + the element that last listed it
};

}  // namespace pebble::neighbor
