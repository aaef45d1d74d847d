//! Names in scope: DEF names, each in the scope of its file or PROTO instance, and the PROTOs
//! each part of a file sees.

use super::Loader;
use crate::error::{Detail, Found, SceneError};
use crate::graph::Link;
use crate::source::{Origin, Resolver, Step, StepKind};
use crate::store::Defined;
use crate::store::{Buf, Names, Storage};
use crate::workspace::Proto;

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    pub(crate) fn declare(&mut self, at: Origin<'a>, proto: Proto<'a>) -> Result<u32, SceneError> {
        let index = self.ws.protos.len() as u32;
        let kind = Detail::TooManyProtos {
            capacity: <S::Protos<Proto<'a>> as Buf<_>>::CAPACITY,
        };
        self.ws
            .protos
            .push(proto)
            .map_err(|_| SceneError::at_origin(at, kind))?;
        Ok(index)
    }

    /// `USE name` written at `at` (the name at `name_at`) in `scope`: a link to the node of the
    /// most recent DEF of `name` (`None` if it places no light), or an error if there is none
    /// or the USE is inside that DEF's own node (a cycle).
    pub(crate) fn use_name(
        &self,
        scope: u32,
        name: &'a str,
        at: Origin<'a>,
        name_at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let node = match self.ws.names.get(&(scope, name)) {
            Some(Defined::Node(node)) => *node,
            Some(Defined::Open) => {
                let kind = Detail::UseCycle(Found::text(name));
                return Err(SceneError::at_origin(name_at, kind));
            }
            None => {
                let kind = Detail::UndefinedName(Found::text(name));
                return Err(SceneError::at_origin(name_at, kind));
            }
        };
        let via = Some(Step {
            kind: StepKind::Use,
            name,
            def: None,
            at,
        });
        Ok(node.map(|node| Link { node, via }))
    }

    /// `DEF name` (written at `at`) in `scope` begins: until [`define`](Self::define) ends it, a
    /// USE of `name` that no earlier DEF defines is inside this one, a cycle.
    pub(crate) fn open_def(
        &mut self,
        scope: u32,
        name: &'a str,
        at: Origin<'a>,
    ) -> Result<(), SceneError> {
        if self.ws.names.contains_key(&(scope, name)) {
            // A USE inside refers to the earlier DEF, as before this one.
            return Ok(());
        }
        if self.ws.names.insert((scope, name), Defined::Open).is_err() {
            let kind = Detail::TooManyNames {
                capacity: <S::Names as Names<'a>>::CAPACITY,
            };
            return Err(SceneError::at_origin(at, kind));
        }
        Ok(())
    }

    /// `DEF name` (written at `at`) in `scope` for what `link` places.
    pub(crate) fn define(
        &mut self,
        scope: u32,
        name: &'a str,
        link: Option<Link<'a>>,
        at: Origin<'a>,
    ) -> Result<(), SceneError> {
        let node = match link {
            Some(link) => Some(self.ws.graph.node_of(link, at)?),
            None => None,
        };
        if self
            .ws
            .names
            .insert((scope, name), Defined::Node(node))
            .is_err()
        {
            let kind = Detail::TooManyNames {
                capacity: <S::Names as Names<'a>>::CAPACITY,
            };
            return Err(SceneError::at_origin(at, kind));
        }
        Ok(())
    }

    /// The PROTO `name` visible from `latest`.
    pub(crate) fn find_proto(&self, name: &str, mut latest: Option<u32>) -> Option<u32> {
        while let Some(i) = latest {
            let p = &self.ws.protos[i as usize];
            if p.name == name {
                return Some(i);
            }
            latest = p.prev;
        }
        None
    }

    /// Forgets the DEF names of `scope`, all recorded since the names table held `mark`.
    pub(crate) fn leave_scope(&mut self, scope: u32, mark: usize) {
        self.ws.names.leave_scope(scope, mark);
    }
}
