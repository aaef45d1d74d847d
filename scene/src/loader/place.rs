//! What a grouping node and a PROTO instance place, for both encodings: a Switch's chosen child
//! and an LOD's first level, with a warning for each child holding lights that is left out, and
//! an instance's body's first node, named by the instance's DEF.

use super::{Ctx, Loader};
use crate::error::SceneError;
use crate::graph::{Link, Open};
use crate::nodes::{Grouping, TransformFields};
use crate::source::{Origin, Resolver, Step};
use crate::store::{Buf, Storage};
use crate::warning::{Warning, WarningKind};
use spotlight::Affine;

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    /// Closes the grouping node `group` opened at `open` (written at `at`), its children under
    /// its `transform` and its `choice` (a Switch's whichChoice, an LOD's first level). Each
    /// child holding lights that the choice leaves out is a [`WarningKind::LeftOut`] at its
    /// first light.
    #[inline(never)]
    pub(crate) fn close_group(
        &mut self,
        open: Open,
        group: &Grouping,
        choice: Option<i32>,
        transform: &TransformFields,
        ctx: Ctx<'a>,
        at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let keep = |i: usize| choice.is_none_or(|c| usize::try_from(c) == Ok(i));
        if let Some(which) = choice {
            for (index, held) in self.ws.graph.left_out(open, keep) {
                let kind = WarningKind::LeftOut {
                    name: held.name,
                    lights: held.lights,
                    by: group.left_out_by(index, which),
                };
                self.warnings.push(Warning { at: held.at, kind });
            }
        }
        let affine = match group.transform {
            true => transform.compose(ctx.file.units),
            false => Affine::IDENTITY,
        };
        let node = self.ws.graph.close(open, keep, affine, at)?;
        Ok(node.map(|node| Link { node, via: None }))
    }

    /// The PROTO instance whose body was read into the node opened at `open`, placed through
    /// `step`: the body's first node (VRML97 §4.8.3), the rest read for their DEFs only. The
    /// instance's DEF (`step.def`) names the light that is that first node (§4.6.2): an
    /// enclosing instance's DEF, named later, names it again, so the outermost instance's DEF
    /// is the light's name, and the body's own DEF stays only where no instance is named.
    pub(crate) fn instanced(
        &mut self,
        open: Open,
        step: Step<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let first = self.ws.graph.first(open);
        self.ws.graph.discard(open);
        self.frames.pop();
        if let (Some(link), Some(def)) = (first, step.def) {
            self.ws.graph.name_light(link, def);
        }
        self.ws.graph.via(first, step, step.at)
    }
}
