//! The loader's working memory: the light graph, the DEF names in scope, the PROTOs in scope and
//! the files included, in capacities the caller chooses.

use crate::file::File;
use crate::graph::{Graph, NodeId};
use crate::store::{Fixed, Storage};
use core::fmt;
use heapless::index_map::FnvIndexMap;

/// The loader's working memory, which the caller may size and place (a `static`, a `Box`):
/// up to `NAMES` DEF names in scope at once (a power of two) and `NODES` entries of the light
/// graph. The graph holds one entry per SpotLight, one per grouping node, PROTO instance or
/// Inline that holds a light, and one per placement of such a node (each child that holds a
/// light, each USE of one); a flat file of `N` lights needs about `N`, each under its own
/// Transform and USEd once about `4·N`.
///
/// Exceeding either is an error ([`TooManyNames`](crate::SceneErrorKind::TooManyNames),
/// [`TooManyNodes`](crate::SceneErrorKind::TooManyNodes)), never a silent drop. On a host,
/// [`VecWorkspace`](crate::VecWorkspace) (feature `alloc`) grows instead.
pub struct Workspace<'a, const NAMES: usize = 64, const NODES: usize = 128> {
    pub(crate) work: Work<'a, Fixed<NAMES, NODES>>,
}

/// The working memory in the storage `S` gives.
pub(crate) struct Work<'a, S: Storage<'a>> {
    pub(crate) graph: Graph<'a, S>,
    pub(crate) names: S::Names,
    pub(crate) protos: S::Protos<Proto<'a>>,
    pub(crate) files: S::Files<Included<'a>>,
}

impl<'a, S: Storage<'a>> Work<'a, S> {
    /// Empties it for a load nesting at most `depth` deep.
    pub(crate) fn reset(&mut self, depth: usize) {
        use crate::store::{Buf, Names};
        self.graph.reset(depth);
        self.names.truncate(0);
        self.protos.truncate(0);
        self.files.truncate(0);
    }
}

/// The loader's working memory on a host (feature `alloc`): every part grows as the scene
/// needs, so a scene loads whatever its number of lights, DEF names, graph nodes, PROTOs and
/// included files, as far as memory holds. Nesting stays bounded by
/// [`Options::depth`](crate::Options::depth).
#[cfg(feature = "alloc")]
pub struct VecWorkspace<'a> {
    pub(crate) work: Work<'a, crate::store::Grow>,
}

#[cfg(feature = "alloc")]
impl VecWorkspace<'_> {
    /// An empty workspace (it allocates as a load fills it).
    pub fn new() -> Self {
        use crate::store::{Buf, Names};
        VecWorkspace {
            work: Work {
                graph: Graph::empty(),
                names: Names::empty(),
                protos: Buf::empty(),
                files: Buf::empty(),
            },
        }
    }
}

#[cfg(feature = "alloc")]
impl Default for VecWorkspace<'_> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(feature = "alloc")]
impl fmt::Debug for VecWorkspace<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("VecWorkspace")
    }
}

/// The workspace [`Scene::load`](crate::Scene::load) and
/// [`Scene::load_bytes`](crate::Scene::load_bytes) use: [`Workspace`]'s default capacities.
pub type DefaultWorkspace<'a> = Workspace<'a>;

impl<const NAMES: usize, const NODES: usize> Workspace<'_, NAMES, NODES> {
    /// An empty workspace.
    pub const fn new() -> Self {
        Workspace {
            work: Work {
                graph: Graph::new(),
                names: FnvIndexMap::new(),
                protos: heapless::Vec::new(),
                files: heapless::Vec::new(),
            },
        }
    }
}

impl<const NAMES: usize, const NODES: usize> Default for Workspace<'_, NAMES, NODES> {
    fn default() -> Self {
        Self::new()
    }
}

/// Its capacities, not what the last load left in it.
impl<const NAMES: usize, const NODES: usize> fmt::Debug for Workspace<'_, NAMES, NODES> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Workspace {{ names: {NAMES}, nodes: {NODES} }}")
    }
}

/// Its capacities, as `Debug` prints them.
#[cfg(feature = "defmt")]
impl<const NAMES: usize, const NODES: usize> defmt::Format for Workspace<'_, NAMES, NODES> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(
            f,
            "Workspace {{ names: {=usize}, nodes: {=usize} }}",
            NAMES,
            NODES
        )
    }
}

/// A PROTO in scope (an EXTERNPROTO that resolved is the PROTO it names).
pub(crate) struct Proto<'a> {
    pub(crate) name: &'a str,
    /// Where its interface and body are written.
    pub(crate) file: File<'a>,
    /// After its interface's `[` (XML: the `<` of its `ProtoDeclare` or `ExternProtoDeclare`).
    pub(crate) interface: usize,
    /// After its body's `{` (XML: the `<` of its `ProtoBody`); `None` for an EXTERNPROTO that
    /// did not resolve.
    pub(crate) body: Option<usize>,
    /// The PROTO declared before it where it is declared (the lookup chain).
    pub(crate) prev: Option<u32>,
    /// The latest PROTO its body sees.
    pub(crate) sees: Option<u32>,
}

/// A file an Inline brought in, by its resolved name: its node, once read.
pub(crate) struct Included<'a> {
    pub(crate) name: &'a str,
    /// `None` while it is being read (so that reading it again is a cycle).
    pub(crate) node: Option<Option<NodeId>>,
}
