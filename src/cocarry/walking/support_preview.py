"""The support geometry over the MPC horizon: footholds, ZMP polygons and their centres.

Footholds are numbered: 0 the current left foot, 1 the current right foot (for a foot in the
air: where it lifted off), then ``2 + j`` for the j-th landing previewed in the horizon. A
foothold's position is ``offset + f[var]``: ``var`` is the index of a footstep decision variable
of the MPC, or -1 for a known position. A closing step (the last step of a stop, beside the
other foot) shares its parent's variable with a constant offset, which keeps the QP linear.

The ZMP polygon at the predicted instant ``t_k`` (k = 1..N) is that of the feet in contact both
in the sample interval before and after ``t_k``. A foot is a rectangle shrunk by the security
margins. Two feet side by side (standing, starting, the final double support of a stop) give
the rectangle between them. Inside the double support that ends a walking step, the ZMP lies in
a box that slides from the old support foot to the new one: its centre is
``(1 - s) p_old + s p_new`` (``s`` the elapsed fraction of the double support) and it is the
intersection of the two foot rectangles, each in its own frame, centred there. The box is in
the convex hull of the two feet for any foot positions (``A n B`` is in ``(1 - s) A + s B`` for
convex A, B that contain their centre), and it stays linear in the footstep variables.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import CocarryError
from cocarry.walking.step_timing import TimingPhase, TimingState
from cocarry.walking.support_phase import FootSide
from cocarry.walking.walking_parameters import WalkingParameters

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

_STANCE = (TimingPhase.STANDING, TimingPhase.STARTING)


@dataclass(frozen=True)
class PreviewedLanding:
    """A touchdown previewed in the horizon.

    Attributes:
        side: Which foot lands.
        boundary: The landing happens at ``t0 + boundary * T``.
        closing: The closing step of a stop (its place is fixed beside its parent).
        frozen: Its place can no longer change (close to touchdown).
        parent: Foothold id of the support foot during its swing.
        liftoff: Foothold id the swing foot lifted off from.
        swing_samples: Duration of its swing in samples.
    """

    side: FootSide
    boundary: int
    closing: bool
    frozen: bool
    parent: int
    liftoff: int
    swing_samples: int


def previewed_landings(
    states: Sequence[TimingState], params: WalkingParameters
) -> list[PreviewedLanding]:
    """Landings of the previewed intervals ``states`` (interval 0 is the current one)."""
    foothold = {FootSide.LEFT: 0, FootSide.RIGHT: 1}
    out: list[PreviewedLanding] = []
    n_ss = params.single_support_samples
    for i, state in enumerate(states[:-1]):
        nxt = states[i + 1]
        if not state.is_swing or nxt.step_index == state.step_index:
            continue
        side = state.support_side.other
        out.append(
            PreviewedLanding(
                side=side,
                boundary=i + 1,
                closing=state.phase is TimingPhase.CLOSING_SWING,
                frozen=i == 0 and state.samples_left <= params.freeze_samples,
                parent=foothold[state.support_side],
                liftoff=foothold[side],
                swing_samples=n_ss,
            )
        )
        foothold[side] = 2 + len(out) - 1
    return out


def _rotation(yaw: float) -> FloatArray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class SupportPreview:
    """Everything the MPC needs about contacts over its horizon.

    Attributes:
        states: Timing intervals 0..N.
        landings: Previewed landings.
        foothold_var: (F,) footstep variable of each foothold, -1 if known.
        foothold_offset: (F, 2) constant part of each foothold position [m].
        foothold_yaw: (F,) yaw of each foothold [rad].
        centre_weight: (N, m) weight of each footstep variable in each instant's polygon
            centre (1 for a single foot, ``1 - s`` and ``s`` inside a double support).
        centre_offset: (N, 2) constant part of each instant's polygon centre [m].
        polygon_yaw: (N,) yaw of each instant's polygon [rad].
        half_extent: (N, 2) half length and half width of each polygon, margins taken [m].
        extra_instant: (E,) instants (0-based) whose polygon is also bounded in a second frame:
            the sliding box of a double support between feet of different yaws.
        extra_yaw: (E,) yaw of that second frame [rad].
        variable_landings: Landing index of each footstep variable.
        kinematic_pairs: (landing var, parent foothold id) of each free landing.
        support_foothold: (N,) the foothold each instant's polygon is attached to.
        terminal_capture: The horizon ends standing: the MPC then keeps the capture point
            of the last instant near the centre of the last polygon, so that the robot stops.
        terminal_side: Lateral sign (+1 left, -1 right) of the support foot at t_N, 0 for two
            feet.
        terminal_weight: (m,) footstep weights of the centre of the foot the capture point
            bound of t_N refers to (the last polygon, or the new foot inside a double support).
        terminal_offset: (2,) constant part of that centre [m].
        terminal_yaw: Yaw of that foot or polygon [rad].
        terminal_half: (2,) half extents of that foot or polygon [m].
    """

    states: tuple[TimingState, ...]
    landings: tuple[PreviewedLanding, ...]
    foothold_var: IntArray
    foothold_offset: FloatArray
    foothold_yaw: FloatArray
    centre_weight: FloatArray
    centre_offset: FloatArray
    polygon_yaw: FloatArray
    half_extent: FloatArray
    extra_instant: IntArray
    extra_yaw: FloatArray
    variable_landings: tuple[int, ...]
    kinematic_pairs: tuple[tuple[int, int], ...]
    support_foothold: IntArray
    terminal_weight: FloatArray
    terminal_offset: FloatArray
    terminal_yaw: float
    terminal_half: FloatArray
    terminal_capture: bool = False
    terminal_side: float = 0.0

    @property
    def n_footsteps(self) -> int:
        """Number of footstep decision variables (per axis)."""
        return len(self.variable_landings)

    @classmethod
    def build(
        cls,
        params: WalkingParameters,
        states: Sequence[TimingState],
        landings: Sequence[PreviewedLanding],
        feet_world: Mapping[FootSide, tuple[float, float, float]],
        landing_yaws: Sequence[float],
        frozen_landing_xy: tuple[float, float] | None,
        cache: dict[tuple[object, ...], ContactTopology] | None = None,
    ) -> SupportPreview:
        """Assemble the geometry.

        Args:
            params: Walking parameters.
            states: Timing intervals 0..N (N + 1 of them).
            landings: From :func:`previewed_landings`.
            feet_world: (x [m], y [m], yaw [rad]) of each foot on the ground (lift-off pose
                for a foot in the air).
            landing_yaws: Yaw of each landing [rad], from the orientation QP.
            frozen_landing_xy: Position of the first landing if it is frozen.
            cache: Optional dict, owned by the caller and used with one ``params`` only,
                that keeps the contact topology (which foothold supports each instant, the
                variables, the centre weights) by timing pattern: it repeats every step.
        """
        first = states[0].step_index
        key = (
            tuple(
                (st.phase, st.samples_left, st.support_side, st.step_index - first) for st in states
            ),
            tuple(landings),
        )
        topo = cache.get(key) if cache is not None else None
        if topo is None:
            topo = ContactTopology.of(params, states, landings)
            if cache is not None:
                if len(cache) >= 256:
                    cache.clear()
                cache[key] = topo
        N = len(states) - 1
        n_fh = 2 + len(landings)
        yaw = np.empty(n_fh)
        offset = np.zeros((n_fh, 2))
        left, right = feet_world[FootSide.LEFT], feet_world[FootSide.RIGHT]
        offset[0] = left[0], left[1]
        offset[1] = right[0], right[1]
        yaw[0], yaw[1] = left[2], right[2]
        yaw[2:] = landing_yaws
        if topo.frozen >= 0:
            if frozen_landing_xy is None:
                raise CocarryError("a frozen landing needs its position")
            offset[topo.frozen] = frozen_landing_xy
        # Closing steps: parent + R(parent yaw) (0, +-spacing).
        for fh, parent, lateral in topo.closing:
            th = float(yaw[parent])
            offset[fh, 0] = offset[parent, 0] - math.sin(th) * lateral
            offset[fh, 1] = offset[parent, 1] + math.cos(th) * lateral
            yaw[fh] = th

        hx = params.foot_length_m / 2 - params.zmp_margin_x_m
        hy = params.foot_width_m / 2 - params.zmp_margin_y_m
        support = topo.support
        centre_offset = offset[support]
        polygon_yaw = yaw[support]
        half = np.empty((N, 2))
        half[:, 0] = hx
        half[:, 1] = hy
        for k, a, b in topo.pairs_at:
            mean_yaw = 0.5 * (yaw[a] + yaw[b])
            c, sn = math.cos(mean_yaw), math.sin(mean_yaw)
            dx, dy = offset[b, 0] - offset[a, 0], offset[b, 1] - offset[a, 1]
            centre_offset[k] = 0.5 * (offset[a] + offset[b])
            polygon_yaw[k] = mean_yaw
            half[k, 0] = max(hx - abs(c * dx + sn * dy) / 2, 0.0)
            half[k, 1] = hy + abs(-sn * dx + c * dy) / 2
        extra_instant: list[int] = []
        extra_yaw: list[float] = []
        for k, old_foot, new_foot, frac in topo.sliding_at:
            # Sliding box of a double support: centre (1 - s) p_old + s p_new, bounded in the
            # frames of both feet.
            centre_offset[k] = (1 - frac) * offset[old_foot] + frac * offset[new_foot]
            if abs(yaw[old_foot] - yaw[new_foot]) > 1e-9:
                extra_instant.append(k)
                extra_yaw.append(float(yaw[old_foot]))
        last = N - 1
        if topo.terminal_foot >= 0:
            # The capture point bound refers to the new support foot.
            terminal_offset = offset[topo.terminal_foot].copy()
            terminal_yaw = float(yaw[topo.terminal_foot])
        else:
            terminal_offset = centre_offset[last].copy()
            terminal_yaw = float(polygon_yaw[last])
        return cls(
            states=tuple(states),
            landings=tuple(landings),
            foothold_var=topo.foothold_var,
            foothold_offset=offset,
            foothold_yaw=yaw,
            centre_weight=topo.weight,
            centre_offset=centre_offset,
            polygon_yaw=polygon_yaw,
            half_extent=half,
            extra_instant=np.array(extra_instant, dtype=np.int64),
            extra_yaw=np.array(extra_yaw, dtype=float),
            variable_landings=topo.variable_landings,
            kinematic_pairs=topo.kinematic_pairs,
            support_foothold=support,
            terminal_weight=topo.terminal_weight,
            terminal_offset=terminal_offset,
            terminal_yaw=terminal_yaw,
            terminal_half=half[last].copy(),
            terminal_capture=topo.terminal_capture,
            terminal_side=topo.terminal_side,
        )


@dataclass(frozen=True)
class ContactTopology:
    """The contact topology of a timing pattern: independent of where the feet are.

    Attributes:
        support: (N,) foothold each instant's polygon is attached to.
        pairs_at: (instant, foot a, foot b) of each two-feet rectangle (standing, starting).
        sliding_at: (instant, old foot, new foot, fraction s) inside a walking double support.
        foothold_var: (F,) footstep variable of each foothold, -1 if known (read-only).
        variable_landings: Landing index of each footstep variable.
        kinematic_pairs: (landing var, parent foothold) of each free landing.
        weight: (N, m) centre weights (read-only).
        closing: (foothold, parent foothold, lateral offset [m]) of each closing step.
        frozen: Foothold of a frozen first landing, -1 if none.
        terminal_foot: Foothold the capture point of t_N refers to inside a double support,
            -1 when it is the last polygon.
        terminal_weight: (m,) footstep weights of that centre (read-only).
        terminal_capture: The horizon ends standing.
        terminal_side: Lateral sign of the support foot at t_N, 0 for two feet.
    """

    support: IntArray
    pairs_at: tuple[tuple[int, int, int], ...]
    sliding_at: tuple[tuple[int, int, int, float], ...]
    foothold_var: IntArray
    variable_landings: tuple[int, ...]
    kinematic_pairs: tuple[tuple[int, int], ...]
    weight: FloatArray
    closing: tuple[tuple[int, int, float], ...]
    frozen: int
    terminal_foot: int
    terminal_weight: FloatArray
    terminal_capture: bool
    terminal_side: float

    @classmethod
    def of(
        cls,
        params: WalkingParameters,
        states: Sequence[TimingState],
        landings: Sequence[PreviewedLanding],
    ) -> ContactTopology:
        N = len(states) - 1
        n_fh = 2 + len(landings)
        # Which landings own a decision variable: the free ones the polygons refer to.
        source = list(range(n_fh))  # foothold whose variable a foothold uses
        for j, landing in enumerate(landings):
            if landing.closing:
                source[2 + j] = source[landing.parent]

        contacts: list[tuple[int, ...]] = []
        foothold = {FootSide.LEFT: 0, FootSide.RIGHT: 1}
        landing_at = {landing.boundary: j for j, landing in enumerate(landings)}
        for i, state in enumerate(states):
            if i in landing_at:
                j = landing_at[i]
                foothold[landings[j].side] = 2 + j
            if state.is_swing:
                contacts.append((foothold[state.support_side],))
            elif state.phase is TimingPhase.TRANSFER:
                # The new support is the most recent foothold.
                new = foothold[state.support_side]
                contacts.append((foothold[state.support_side.other], new))
            else:
                contacts.append((foothold[FootSide.LEFT], foothold[FootSide.RIGHT]))

        support = np.empty(N, dtype=np.int64)
        pair_partner = np.full(N, -1, dtype=np.int64)
        # Inside a walking double support: the old foot and the fraction s of the transfer.
        sliding_from = np.full(N, -1, dtype=np.int64)
        sliding_s = np.zeros(N)
        n_ds = params.double_support_samples
        for k in range(1, N + 1):
            before, after = states[k - 1], states[k]
            both = [f for f in contacts[k - 1] if f in contacts[k]]
            if len(both) == 1:
                support[k - 1] = both[0]
            elif before.phase in _STANCE and after.phase in _STANCE:
                support[k - 1], pair_partner[k - 1] = both[0], both[1]
            elif (
                before.phase is TimingPhase.TRANSFER
                and after.phase is TimingPhase.TRANSFER
                and before.step_index == after.step_index
            ):
                old_foot, new_foot = contacts[k - 1]
                support[k - 1], sliding_from[k - 1] = new_foot, old_foot
                sliding_s[k - 1] = (n_ds - before.samples_left + 1) / n_ds
            else:
                support[k - 1] = max(both)
        used = (
            {source[int(f)] for f in support}
            | {source[int(f)] for f in pair_partner if f >= 0}
            | {source[int(f)] for f in sliding_from if f >= 0}
        )
        for j in reversed(range(len(landings))):
            # The parent of a referenced landing carries its kinematic constraint.
            if 2 + j in used or (landings[j].closing and source[2 + j] in used):
                used.add(source[landings[j].parent])
        variable_landings: list[int] = []
        fh_var = np.full(n_fh, -1, dtype=np.int64)
        frozen = -1
        for j, landing in enumerate(landings):
            fh = 2 + j
            if landing.closing:
                continue
            if landing.frozen:
                frozen = fh
            elif fh in used:
                fh_var[fh] = len(variable_landings)
                variable_landings.append(j)
        closing = []
        for j, landing in enumerate(landings):
            if landing.closing:
                fh = 2 + j
                fh_var[fh] = fh_var[landing.parent]
                closing.append(
                    (fh, landing.parent, landing.side.lateral_sign * params.feet_spacing_m)
                )

        def side_of(fh: int) -> float:
            if fh < 2:
                return 1.0 if fh == 0 else -1.0
            return landings[fh - 2].side.lateral_sign

        m = len(variable_landings)
        weight = np.zeros((N, m))
        for k in range(N):
            var = fh_var[support[k]]
            if var >= 0:
                weight[k, var] = 1.0
        sliding_at = []
        for k in np.flatnonzero(sliding_from >= 0).tolist():
            new_foot, old_foot, frac = int(support[k]), int(sliding_from[k]), float(sliding_s[k])
            weight[k] *= frac
            var = fh_var[old_foot]
            if var >= 0:
                weight[k, var] += 1 - frac
            sliding_at.append((k, old_foot, new_foot, frac))
        pairs_at = tuple(
            (k, int(support[k]), int(pair_partner[k]))
            for k in np.flatnonzero(pair_partner >= 0).tolist()
        )
        last = N - 1
        terminal_weight = weight[last].copy()
        terminal_foot = -1
        if sliding_from[last] >= 0:
            terminal_foot = int(support[last])
            terminal_weight[:] = 0.0
            if fh_var[terminal_foot] >= 0:
                terminal_weight[fh_var[terminal_foot]] = 1.0
        pairs = tuple((int(fh_var[2 + j]), landings[j].parent) for j in variable_landings)
        for array in (support, fh_var, weight, terminal_weight):
            array.setflags(write=False)
        return cls(
            support=support,
            pairs_at=pairs_at,
            sliding_at=tuple(sliding_at),
            foothold_var=fh_var,
            variable_landings=tuple(variable_landings),
            kinematic_pairs=pairs,
            weight=weight,
            closing=tuple(closing),
            frozen=frozen,
            terminal_foot=terminal_foot,
            terminal_weight=terminal_weight,
            terminal_capture=bool(pair_partner[N - 1] >= 0),
            terminal_side=0.0 if pair_partner[N - 1] >= 0 else side_of(int(support[N - 1])),
        )
