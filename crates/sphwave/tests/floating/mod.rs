//! Floating bodies (issue 17), in one test binary: the conservation laws of the
//! fluid-body coupling and the builder's checks (`bodies`), and floating boxes in a
//! tank of still water (`boxes`, and in 3D `boxes_3d`).

mod bodies;
mod boxes;
mod boxes_3d;
