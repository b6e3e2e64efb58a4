//! The engine's ships, front to back, as one slice ([`ShipList`] derefs to
//! `[Ship]`).
//!
//! Ships leave at the front of the list (the ships furthest down the
//! fairway) and enter near its back. Removing them from a `Vec` one step at
//! a time would move every ship present each time one leaves: on a wide
//! fairway, where ships leave every step, that was the whole list copied
//! every step. The ships that have left are instead only skipped, and
//! removed together once they are [`COMPACT_EVERY`]-th of the storage, so
//! that each removal moves at most that many ships per ship removed.

use std::ops::{Deref, DerefMut};

use crate::fleet::ship::Ship;

/// The share of the storage that ships which have left may hold before
/// they are removed: 1 in this many. Each ship that leaves then costs at
/// most this many ships moved, and the storage holds at most
/// `1/COMPACT_EVERY` more than the ships present (3 B a ship of 200 B).
pub const COMPACT_EVERY: usize = 64;

/// Ships front to back, the ships that have left skipped until removed.
#[derive(Debug, Clone, Default)]
pub struct ShipList {
    /// Every ship kept: those that have left first, then the ships present.
    all: Vec<Ship>,
    /// How many of `all` have left.
    left: usize,
}

impl ShipList {
    /// Adds `ship` at the back.
    pub fn push(&mut self, ship: Ship) {
        self.all.push(ship);
    }

    /// Inserts `ship` at index `at` of the ships present.
    pub fn insert(&mut self, at: usize, ship: Ship) {
        self.all.insert(self.left + at, ship);
    }

    /// Removes the first `count` ships present.
    pub fn remove_front(&mut self, count: usize) {
        assert!(
            count <= self.len(),
            "{count} ships removed of {}",
            self.len()
        );
        self.left += count;
        if self.left * COMPACT_EVERY >= self.all.len() {
            self.all.drain(..self.left);
            self.left = 0;
        }
    }
}

impl Deref for ShipList {
    type Target = [Ship];

    fn deref(&self) -> &[Ship] {
        &self.all[self.left..]
    }
}

impl DerefMut for ShipList {
    fn deref_mut(&mut self) -> &mut [Ship] {
        &mut self.all[self.left..]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ship(id: u64) -> Ship {
        Ship::for_tests(id, 0.0, 0.0)
    }

    /// A list of `count` ships, ids `0..count`.
    fn list_of(count: u64) -> ShipList {
        let mut list = ShipList::default();
        for id in 0..count {
            list.push(ship(id));
        }
        list
    }

    fn ids(list: &ShipList) -> Vec<u64> {
        list.iter().map(|s| s.id).collect()
    }

    #[test]
    fn removed_ships_are_gone_and_inserts_land_among_the_rest() {
        let mut list = list_of(10);
        list.remove_front(3);
        assert_eq!(ids(&list), [3, 4, 5, 6, 7, 8, 9]);
        list.insert(1, ship(100));
        list.insert(list.len(), ship(101));
        assert_eq!(ids(&list), [3, 100, 4, 5, 6, 7, 8, 9, 101]);
        list[0].id = 42;
        assert_eq!(list[0].id, 42);
        list.remove_front(9);
        assert!(list.is_empty());
        list.push(ship(7));
        assert_eq!(ids(&list), [7]);
    }

    #[test]
    fn ships_that_left_are_removed_at_a_64th_of_the_storage() {
        let mut list = list_of(640);
        // 9 of 640 is less than a 64th: kept, and skipped.
        list.remove_front(9);
        assert_eq!((list.left, list.all.len()), (9, 640));
        // The 10th makes a 64th: all ten are removed at once.
        list.remove_front(1);
        assert_eq!((list.left, list.all.len()), (0, 630));
        assert_eq!(list[0].id, 10);
    }

    #[test]
    #[should_panic(expected = "3 ships removed of 2")]
    fn removing_more_ships_than_are_present_panics() {
        let mut list = list_of(2);
        list.remove_front(3);
    }
}
