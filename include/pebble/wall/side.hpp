#pragma once
// Which side of a closed surface of revolution the elements are on.
namespace pebble::wall {

enum class side { inside, outside };

}  // namespace pebble::wall
