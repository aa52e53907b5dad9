//! The library's errors in the user's language.
