//! Generated interface descriptions.
