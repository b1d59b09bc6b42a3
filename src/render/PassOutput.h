#pragma once
// What a pass that draws the scene writes: the colours shown, or the cell ids picking reads back
// (shaders/id.frag). Private to the renderer.
namespace landsite {

enum class PassOutput { Colours, CellIds };

}  // namespace landsite
