#pragma once
// What every per-contact history type (of a contact law or a rolling model) must offer besides
// being regular: a default value meaning "no contact yet", and a change of sides.
namespace pebble {

/// mirror() turns a history into the one the same contact has from the other body's side: the
/// neighbour list swaps a pair's sides when the bodies are re-sorted in space. A history
/// without a direction does nothing.
template <class H>
concept MirrorableHistory = requires(H h) {
  { h.mirror() }
  noexcept;
};

}  // namespace pebble
