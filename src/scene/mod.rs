//! Placeholder: the scene module is being written.
