//! Floating bodies (issue 17), in one test binary: the conservation laws of the
//! fluid-body coupling and the builder's checks (`bodies`), and floating boxes in a
//! tank of still water (`boxes`).

mod bodies;
mod boxes;
