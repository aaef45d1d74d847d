//! Where the loader keeps what it builds: in capacities the caller fixes (`heapless`, no
//! allocator: the firmware's [`Workspace`](crate::Workspace) and [`Scene`](crate::Scene)), or,
//! with the `alloc` feature, in storage that grows as the scene needs
//! ([`VecWorkspace`](crate::VecWorkspace), [`VecScene`](crate::VecScene)). One reader serves
//! both: it is generic over [`Storage`].

use crate::limits::{MAX_FILES, MAX_NESTING, MAX_PROTOS};
use core::ops::{Deref, DerefMut};
use heapless::index_map::FnvIndexMap;

/// A list the loader pushes to: full at [`CAPACITY`](Buf::CAPACITY) (a heapless vector) or
/// never (an allocated one).
pub(crate) trait Buf<T>: Deref<Target = [T]> + DerefMut {
    /// How many items it holds at most (`usize::MAX`: as many as memory holds).
    const CAPACITY: usize;
    fn empty() -> Self;
    /// Adds `item` at the end, or gives it back if the list is full.
    fn push(&mut self, item: T) -> Result<(), T>;
    fn pop(&mut self) -> Option<T>;
    fn truncate(&mut self, len: usize);
}

impl<T, const N: usize> Buf<T> for heapless::Vec<T, N> {
    const CAPACITY: usize = N;
    fn empty() -> Self {
        heapless::Vec::new()
    }
    fn push(&mut self, item: T) -> Result<(), T> {
        heapless::Vec::push(self, item)
    }
    fn pop(&mut self) -> Option<T> {
        heapless::Vec::pop(self)
    }
    fn truncate(&mut self, len: usize) {
        heapless::Vec::truncate(self, len)
    }
}

#[cfg(feature = "alloc")]
impl<T> Buf<T> for alloc::vec::Vec<T> {
    const CAPACITY: usize = usize::MAX;
    fn empty() -> Self {
        alloc::vec::Vec::new()
    }
    fn push(&mut self, item: T) -> Result<(), T> {
        alloc::vec::Vec::push(self, item);
        Ok(())
    }
    fn pop(&mut self) -> Option<T> {
        alloc::vec::Vec::pop(self)
    }
    fn truncate(&mut self, len: usize) {
        alloc::vec::Vec::truncate(self, len)
    }
}

/// A built node's index in the light graph.
pub(crate) type NodeId = u32;

/// What a DEF name in scope stands for.
#[derive(Clone, Copy)]
pub(crate) enum Defined {
    /// Its node is being read: a USE of the name now is inside its own DEF, a cycle.
    Open,
    /// Its node, or `None` if it places no light.
    Node(Option<NodeId>),
}

/// A DEF name's key: its scope and the name.
pub(crate) type Key<'a> = (u32, &'a str);

/// The DEF names in scope, in the order they were first defined.
pub(crate) trait Names<'a> {
    /// How many names it holds at most.
    const CAPACITY: usize;
    #[cfg_attr(not(feature = "alloc"), allow(dead_code))]
    fn empty() -> Self;
    fn get(&self, key: &Key<'a>) -> Option<&Defined>;
    fn contains_key(&self, key: &Key<'a>) -> bool;
    /// Sets `key` to `value` (a key already there keeps its place); `Err` if it is full.
    fn insert(&mut self, key: Key<'a>, value: Defined) -> Result<(), ()>;
    fn len(&self) -> usize;
    /// Forgets the names recorded since it held `len`.
    fn truncate(&mut self, len: usize);
    /// Forgets the names of `scope` among those recorded since it held `mark`.
    fn leave_scope(&mut self, scope: u32, mark: usize);
}

impl<'a, const N: usize> Names<'a> for FnvIndexMap<Key<'a>, Defined, N> {
    const CAPACITY: usize = N;
    fn empty() -> Self {
        FnvIndexMap::new()
    }
    fn get(&self, key: &Key<'a>) -> Option<&Defined> {
        FnvIndexMap::get(self, key)
    }
    fn contains_key(&self, key: &Key<'a>) -> bool {
        FnvIndexMap::contains_key(self, key)
    }
    fn insert(&mut self, key: Key<'a>, value: Defined) -> Result<(), ()> {
        FnvIndexMap::insert(self, key, value)
            .map(|_| ())
            .map_err(|_| ())
    }
    fn len(&self) -> usize {
        FnvIndexMap::len(self)
    }
    fn truncate(&mut self, len: usize) {
        FnvIndexMap::truncate(self, len)
    }
    fn leave_scope(&mut self, scope: u32, mark: usize) {
        for i in (mark..FnvIndexMap::len(self)).rev() {
            let key = self.get_index(i).map(|(k, _)| *k);
            if let Some(key) = key.filter(|k| k.0 == scope) {
                self.swap_remove(&key);
            }
        }
    }
}

/// The DEF names in scope, growing: a search tree and the keys in the order recorded.
#[cfg(feature = "alloc")]
pub(crate) struct GrowNames<'a> {
    map: alloc::collections::BTreeMap<Key<'a>, Defined>,
    order: alloc::vec::Vec<Key<'a>>,
}

#[cfg(feature = "alloc")]
impl<'a> Names<'a> for GrowNames<'a> {
    const CAPACITY: usize = usize::MAX;
    fn empty() -> Self {
        GrowNames {
            map: alloc::collections::BTreeMap::new(),
            order: alloc::vec::Vec::new(),
        }
    }
    fn get(&self, key: &Key<'a>) -> Option<&Defined> {
        self.map.get(key)
    }
    fn contains_key(&self, key: &Key<'a>) -> bool {
        self.map.contains_key(key)
    }
    fn insert(&mut self, key: Key<'a>, value: Defined) -> Result<(), ()> {
        if self.map.insert(key, value).is_none() {
            self.order.push(key);
        }
        Ok(())
    }
    fn len(&self) -> usize {
        self.order.len()
    }
    fn truncate(&mut self, len: usize) {
        for key in self.order.drain(len.min(self.order.len())..) {
            self.map.remove(&key);
        }
    }
    fn leave_scope(&mut self, scope: u32, mark: usize) {
        let mark = mark.min(self.order.len());
        let map = &mut self.map;
        let mut kept = mark;
        for i in mark..self.order.len() {
            let key = self.order[i];
            if key.0 == scope {
                map.remove(&key);
            } else {
                self.order[kept] = key;
                kept += 1;
            }
        }
        self.order.truncate(kept);
    }
}

/// How a workspace stores what the loader builds.
pub(crate) trait Storage<'a> {
    /// The light graph's nodes, links and pending children.
    type Graph<T>: Buf<T>;
    /// The PROTOs in scope.
    type Protos<T>: Buf<T>;
    /// The files included.
    type Files<T>: Buf<T>;
    /// The PROTO instances being read, and the files whose declarations are being read.
    type Nesting<T>: Buf<T>;
    /// The DEF names in scope.
    type Names: Names<'a>;
}

/// Heapless storage: `NAMES` DEF names and `NODES` graph entries, the PROTOs, files and
/// nesting in the crate's limits.
pub(crate) struct Fixed<const NAMES: usize, const NODES: usize>;

impl<'a, const NAMES: usize, const NODES: usize> Storage<'a> for Fixed<NAMES, NODES> {
    type Graph<T> = heapless::Vec<T, NODES>;
    type Protos<T> = heapless::Vec<T, MAX_PROTOS>;
    type Files<T> = heapless::Vec<T, MAX_FILES>;
    type Nesting<T> = heapless::Vec<T, MAX_NESTING>;
    type Names = FnvIndexMap<Key<'a>, Defined, NAMES>;
}

/// Allocated storage, as large as the scene needs.
#[cfg(feature = "alloc")]
pub(crate) struct Grow;

#[cfg(feature = "alloc")]
impl<'a> Storage<'a> for Grow {
    type Graph<T> = alloc::vec::Vec<T>;
    type Protos<T> = alloc::vec::Vec<T>;
    type Files<T> = alloc::vec::Vec<T>;
    type Nesting<T> = alloc::vec::Vec<T>;
    type Names = GrowNames<'a>;
}
