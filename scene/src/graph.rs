//! The light graph: what the encodings read, reduced to what places lights.
//!
//! Each encoding walks its file once and builds, bottom up, the SpotLights and the grouping nodes
//! that hold lights, each with its local transform. A grouping node's children are collected as
//! links while it is open and stored when it closes, so its fields may follow its children. A
//! node that places no light is never stored. `USE` links to an already built node, so any number
//! of USEs costs one link each; the scene's lights come from one walk of the finished graph,
//! composing transforms on the way down ([`Graph::place`]).

use crate::error::{Detail, SceneError};
use crate::placed::PlacedLight;
use crate::source::{Chain, Origin, Step};
use crate::store::{Buf, Storage};
use spotlight::{Affine, SpotLight};

pub(crate) use crate::store::NodeId;

enum Node<'a> {
    Light {
        name: Option<&'a str>,
        light: SpotLight,
        at: Origin<'a>,
    },
    Group {
        transform: Affine,
        at: Origin<'a>,
        /// `links[first..first + len]`.
        first: u32,
        len: u32,
        /// The depth of the deepest light below, counting this node.
        depth: u32,
        /// How many lights it places (saturating).
        lights: u32,
        /// Whether it only wraps its one child to keep that link's step ([`Graph::node_of`]):
        /// the same node as the child, for naming.
        wrapper: bool,
    },
}

/// How deep the lights below `node` are, counting it.
fn node_depth(node: &Node<'_>) -> u32 {
    match node {
        Node::Light { .. } => 1,
        Node::Group { depth, .. } => *depth,
    }
}

/// How many lights `node` places (saturating).
fn node_lights(node: &Node<'_>) -> u32 {
    match node {
        Node::Light { .. } => 1,
        Node::Group { lights, .. } => *lights,
    }
}

/// What a child left out by a Switch or an LOD holds: how many lights it places, and the first
/// of them (its name and where it is written).
pub(crate) struct Held<'a> {
    pub lights: u32,
    pub name: Option<&'a str>,
    pub at: Origin<'a>,
}

/// An edge of the graph: a child, and the USE, PROTO instance or Inline that put it there.
#[derive(Clone, Copy)]
pub(crate) struct Link<'a> {
    pub node: NodeId,
    pub via: Option<Step<'a>>,
}

/// Where an open grouping node's children start among the pending links, and where its
/// parent's started.
#[derive(Clone, Copy)]
pub(crate) struct Open {
    start: usize,
    outer: usize,
}

/// A child of an open grouping node: a link, or a run of children that place nothing (kept
/// as a count, so that a Switch's indices count every child and a million USEs of a light-less
/// node take one entry).
#[derive(Clone, Copy)]
enum Pending<'a> {
    Link(Link<'a>),
    Nothing(u32),
}

impl Pending<'_> {
    /// How many children this stands for.
    fn count(&self) -> usize {
        match self {
            Pending::Link(_) => 1,
            Pending::Nothing(n) => *n as usize,
        }
    }
}

/// The graph under construction, in the storage `S` gives (holding at most its capacity of
/// nodes and of links).
pub(crate) struct Graph<'a, S: Storage<'a>> {
    nodes: S::Graph<Node<'a>>,
    links: S::Graph<Link<'a>>,
    /// The children of the open grouping nodes, innermost last.
    pending: S::Graph<Pending<'a>>,
    /// Where the innermost open node's children start.
    floor: usize,
    /// The deepest a node may be (its lights' depth below it, counting it): the load's
    /// [`Options::depth`](crate::Options::depth).
    limit: usize,
}

fn full<'a, S: Storage<'a>>(at: Origin<'_>) -> SceneError {
    let capacity = <S::Graph<Node<'a>> as Buf<Node<'a>>>::CAPACITY;
    SceneError::at_origin(at, Detail::TooManyNodes { capacity })
}

impl<'a, const NAMES: usize, const NODES: usize> Graph<'a, crate::store::Fixed<NAMES, NODES>> {
    pub(crate) const fn new() -> Self {
        Graph {
            nodes: heapless::Vec::new(),
            links: heapless::Vec::new(),
            pending: heapless::Vec::new(),
            floor: 0,
            limit: crate::limits::MAX_DEPTH,
        }
    }
}

impl<'a, S: Storage<'a>> Graph<'a, S> {
    /// An empty graph, in storage that starts empty.
    #[cfg_attr(not(feature = "alloc"), allow(dead_code))]
    pub(crate) fn empty() -> Self {
        Graph {
            nodes: Buf::empty(),
            links: Buf::empty(),
            pending: Buf::empty(),
            floor: 0,
            limit: crate::limits::MAX_DEPTH,
        }
    }

    /// Empties the graph for a load nesting at most `limit` deep.
    pub(crate) fn reset(&mut self, limit: usize) {
        self.nodes.truncate(0);
        self.links.truncate(0);
        self.pending.truncate(0);
        self.floor = 0;
        self.limit = limit;
    }

    /// Builds a SpotLight node.
    pub(crate) fn light(
        &mut self,
        name: Option<&'a str>,
        light: SpotLight,
        at: Origin<'a>,
    ) -> Result<NodeId, SceneError> {
        let id = self.nodes.len() as NodeId;
        self.nodes
            .push(Node::Light { name, light, at })
            .map_err(|_| full::<S>(at))?;
        Ok(id)
    }

    /// Opens a grouping node: the links added until [`close`](Self::close) are its children.
    pub(crate) fn open(&mut self) -> Open {
        let open = Open {
            start: self.pending.len(),
            outer: self.floor,
        };
        self.floor = open.start;
        open
    }

    /// Adds a child to the innermost open node: a link, or `None` for a child placing nothing.
    pub(crate) fn child(
        &mut self,
        link: Option<Link<'a>>,
        at: Origin<'a>,
    ) -> Result<(), SceneError> {
        let inner = self.pending.len() > self.floor;
        let entry = match (link, self.pending.last_mut()) {
            (Some(link), _) => Pending::Link(link),
            (None, Some(Pending::Nothing(n))) if inner && *n < u32::MAX => {
                *n += 1;
                return Ok(());
            }
            (None, _) => Pending::Nothing(1),
        };
        self.pending.push(entry).map_err(|_| full::<S>(at))
    }

    /// The links collected since `open`, with each child's index among its siblings.
    fn collected(&self, open: Open) -> impl Iterator<Item = (usize, &Link<'a>)> {
        collected(&self.pending[open.start..])
    }

    /// Forgets the children collected since `open`, which stays open (a field given again).
    pub(crate) fn clear(&mut self, open: Open) {
        self.pending.truncate(open.start);
    }

    /// Closes the node opened at `open`, keeping the children `keep` selects by index, under
    /// `transform`. Returns the node, or `None` if it places no light.
    pub(crate) fn close(
        &mut self,
        open: Open,
        keep: impl Fn(usize) -> bool,
        transform: Affine,
        at: Origin<'a>,
    ) -> Result<Option<NodeId>, SceneError> {
        self.close_as(open, keep, transform, at, false)
    }

    /// [`close`](Self::close), the node marked as a wrapper or not.
    fn close_as(
        &mut self,
        open: Open,
        keep: impl Fn(usize) -> bool,
        transform: Affine,
        at: Origin<'a>,
        wrapper: bool,
    ) -> Result<Option<NodeId>, SceneError> {
        let first = self.links.len();
        let mut depth = 0u32;
        let mut lights = 0u32;
        for (index, link) in collected(&self.pending[open.start..]) {
            if keep(index) {
                let node = &self.nodes[link.node as usize];
                depth = depth.max(node_depth(node));
                lights = lights.saturating_add(node_lights(node));
                self.links.push(*link).map_err(|_| full::<S>(at))?;
            }
        }
        self.discard(open);
        let len = self.links.len() - first;
        if len == 0 {
            return Ok(None);
        }
        if depth as usize >= self.limit {
            let limit = self.limit;
            return Err(SceneError::at_origin(at, Detail::TooDeep { limit }));
        }
        let id = self.nodes.len() as NodeId;
        let node = Node::Group {
            transform,
            at,
            first: first as u32,
            len: len as u32,
            depth: depth + 1,
            lights,
            wrapper,
        };
        self.nodes.push(node).map_err(|_| full::<S>(at))?;
        Ok(Some(id))
    }

    /// The children collected since `open` that `keep` leaves out, each with what it holds.
    pub(crate) fn left_out<'g>(
        &'g self,
        open: Open,
        keep: impl Fn(usize) -> bool + 'g,
    ) -> impl Iterator<Item = (usize, Held<'a>)> + 'g {
        self.collected(open)
            .filter(move |(index, _)| !keep(*index))
            .map(|(index, link)| (index, self.held(link.node)))
    }

    /// What `node` holds: its lights and the first of them, found by its first children.
    fn held(&self, mut node: NodeId) -> Held<'a> {
        let lights = node_lights(&self.nodes[node as usize]);
        loop {
            match &self.nodes[node as usize] {
                Node::Light { name, at, .. } => {
                    return Held {
                        lights,
                        name: *name,
                        at: *at,
                    }
                }
                Node::Group { first, .. } => node = self.links[*first as usize].node,
            }
        }
    }

    /// Names the light `link` places, if it is one (through the wrappers that keep steps):
    /// a PROTO instance's DEF names the light that is its body's first node.
    pub(crate) fn name_light(&mut self, link: Link<'a>, def: &'a str) {
        let mut node = link.node;
        loop {
            match &mut self.nodes[node as usize] {
                Node::Light { name, .. } => {
                    *name = Some(def);
                    return;
                }
                Node::Group {
                    wrapper: true,
                    first,
                    ..
                } => node = self.links[*first as usize].node,
                Node::Group { .. } => return,
            }
        }
    }

    /// The first child collected since `open` (a PROTO body's first node is its instance).
    pub(crate) fn first(&self, open: Open) -> Option<Link<'a>> {
        self.collected(open)
            .next()
            .filter(|(index, _)| *index == 0)
            .map(|(_, link)| *link)
    }

    /// `link` as placed through `step` (a PROTO instance, an Inline), one step per link.
    pub(crate) fn via(
        &mut self,
        link: Option<Link<'a>>,
        step: Step<'a>,
        at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let Some(link) = link else {
            return Ok(None);
        };
        let node = self.node_of(link, at)?;
        Ok(Some(Link {
            node,
            via: Some(step),
        }))
    }

    /// A node that places what `link` places, its step included: the link's own node, or one
    /// wrapping the link if it records a step (so that a USE of a DEF'd PROTO instance or Inline
    /// keeps that step in its lights' chains).
    pub(crate) fn node_of(&mut self, link: Link<'a>, at: Origin<'a>) -> Result<NodeId, SceneError> {
        if link.via.is_none() {
            return Ok(link.node);
        }
        let open = self.open();
        self.child(Some(link), at)?;
        // The link holds a light, so the wrapper does too.
        let wrapper = self.close_as(open, |_| true, Affine::IDENTITY, at, true)?;
        Ok(wrapper.unwrap_or(link.node))
    }

    /// Drops the children of the node opened at `open` (a Switch's, a proxy's): their nodes stay
    /// built for later USEs, but this node does not place them.
    pub(crate) fn discard(&mut self, open: Open) {
        self.pending.truncate(open.start);
        self.floor = open.outer;
    }

    /// The children collected since `open`, placed at the top of the scene, into `lights`.
    pub(crate) fn place<L: Buf<PlacedLight<'a>>>(
        &self,
        open: Open,
        lights: &mut L,
    ) -> Result<(), SceneError> {
        let mut chain = Chain::default();
        for (_, link) in self.collected(open) {
            self.walk(link, Affine::IDENTITY, &mut chain, lights)?;
        }
        Ok(())
    }

    fn walk<L: Buf<PlacedLight<'a>>>(
        &self,
        link: &Link<'a>,
        ancestors: Affine,
        chain: &mut Chain<'a>,
        lights: &mut L,
    ) -> Result<(), SceneError> {
        let outer = chain.mark();
        if let Some(step) = link.via {
            chain.push(step);
        }
        match &self.nodes[link.node as usize] {
            Node::Light { name, light, at } => {
                place_light(*name, light, ancestors, *at, chain, lights)?;
            }
            Node::Group {
                transform,
                at,
                first,
                len,
                ..
            } => {
                let inner = ancestors.then_apply(transform);
                if !inner.is_finite() {
                    return Err(SceneError::at_origin(*at, Detail::TransformOverflow));
                }
                let children = &self.links[*first as usize..(*first + *len) as usize];
                for child in children {
                    self.walk(child, inner, chain, lights)?;
                }
            }
        }
        chain.reset(outer);
        Ok(())
    }
}

/// Adds the light placed under `ancestors` through `chain` to `lights` (kept out of
/// [`Graph::walk`], which recurses per level, so that its frame stays small).
#[inline(never)]
fn place_light<'a, L: Buf<PlacedLight<'a>>>(
    name: Option<&'a str>,
    light: &SpotLight,
    ancestors: Affine,
    at: Origin<'a>,
    chain: &Chain<'a>,
    lights: &mut L,
) -> Result<(), SceneError> {
    let placed = PlacedLight {
        name,
        light: *light,
        ancestors,
        origin: at,
        chain: chain.clone(),
    };
    if lights.push(placed).is_err() {
        let at = chain.steps().first().map_or(at, |s| s.at);
        let capacity = L::CAPACITY;
        return Err(SceneError::at_origin(
            at,
            Detail::TooManyLights { capacity },
        ));
    }
    Ok(())
}

/// The links among `pending`, with each child's index among its siblings.
fn collected<'p, 'a>(pending: &'p [Pending<'a>]) -> impl Iterator<Item = (usize, &'p Link<'a>)> {
    let mut index = 0;
    pending.iter().filter_map(move |p| {
        let at = index;
        index += p.count();
        match p {
            Pending::Link(link) => Some((at, link)),
            Pending::Nothing(_) => None,
        }
    })
}
