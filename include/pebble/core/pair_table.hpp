#pragma once
// The pair constants of a simulator, per ordered material pair: what its contact law and its
// rolling model derive from the two materials and their pair parameters, computed once (no
// logarithm, root finding or division by a material constant in the force loop). Each policy
// owns its constants (its `coefficients` type and `derive`); this table only stores them.
#include <pebble/core/materials.hpp>

#include <cstdint>
#include <vector>

namespace pebble {

/// What the force loop reads for one material pair: the contact law's constants and the
/// rolling model's (an empty type for a model that has none takes no bytes).
template <class Contact, class Rolling>
struct pair_constants {
  typename Contact::coefficients contact{};
  [[no_unique_address]] typename Rolling::coefficients rolling{};
};

/// Square table over material ids; pairs the user did not define are flagged as missing.
template <class Contact, class Rolling>
class pair_table {
 public:
  using entry = pair_constants<Contact, Rolling>;

  pair_table(const materials& mats, const Contact& law, const Rolling& rolling)
      : n_(mats.size()), entries_(n_ * n_), defined_(n_ * n_) {
    for (std::uint32_t a = 0; a < n_; ++a)
      for (std::uint32_t b = 0; b < n_; ++b) {
        const material_id ia{a}, ib{b};
        if (!mats.has_pair(ia, ib)) continue;
        const pair_parameters& p = mats.pair(ia, ib);
        entries_[a * n_ + b] = {law.derive(mats[ia], mats[ib], p),
                                rolling.derive(mats[ia], mats[ib], p)};
        defined_[a * n_ + b] = true;
      }
  }
  const entry& operator()(std::uint32_t a, std::uint32_t b) const noexcept {
    return entries_[a * n_ + b];
  }
  const entry& operator()(material_id a, material_id b) const noexcept {
    return (*this)(a.index, b.index);
  }
  /// The constants of material a with every material, indexed by the other's id.
  const entry* row(std::uint32_t a) const noexcept { return entries_.data() + a * n_; }
  bool defined(std::uint32_t a, std::uint32_t b) const noexcept { return defined_[a * n_ + b]; }
  std::size_t materials() const noexcept { return n_; }

  /// Writes or reads the derived constants (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(n_, entries_, defined_);
    a.require(entries_.size() == n_ * n_ && defined_.size() == n_ * n_,
              "the pair table does not match the materials");
  }

 private:
  std::size_t n_;
  std::vector<entry> entries_;
  std::vector<bool> defined_;
};

}  // namespace pebble
