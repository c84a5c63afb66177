//! What the course's measuring tools share (see the binaries in
//! `figures/` and `report/`).

pub mod svg;
