#pragma once
/// The built-in component library. Its components register themselves when
/// the library loads; calling this from a program's main makes the link
/// explicit, so that no linker drops the library as unused.

namespace flexgraph {

/// Returns the number of component variants registered by the built-in library.
int builtinComponentCount();

} // namespace flexgraph
