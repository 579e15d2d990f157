"""From clauses to a task: chains of visits, things to avoid and places to keep coming back to.

A :class:`Chain` is an ordered list of visits by one robot (or some robot / every robot), each
within a window relative to the visit before it, optionally guarded ("not_enter(X) until the
first visit").  Connectives decide where each clause's visit goes:

- 'then', 'afterwards', 'finally', 'which then ...', 'continue to' append it to the chains of the
  clauses just before (all of them: 'robot 1 fetches A and robot 2 fetches B; then each returns');
- 'after Y' / 'once you have Y' put Y before it ('go to B after visiting A' is A then B);
- 'X before Y' puts Y after X, except that going through a passage (a door) before is a
  precedence: 'the key before its door' is not_enter(door) until enter(key);
- 'do not enter X until Y', 'X is locked until Y', 'never X without Y', 'X only after Y' guard
  the chain that starts with Y ('door 2 only after key 2', with no verb of its own, only guards);
- 'while', 'and', 'also' start a chain of their own.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

from autotamp.stl.ast import UNBOUNDED, Interval
from autotamp.translate.offline.clauses import Clause, Crew
from autotamp.translate.offline.lexicon import PASSAGE_CONCEPTS, RECURRENT_CONCEPTS, Kind, Verb
from autotamp.translate.offline.phrases import Target
from autotamp.translate.offline.scene import NO_MATCH, Scene

__all__ = ["AssemblyError", "Avoid", "Chain", "Item", "PlacelessClause", "Recur", "Step", "assemble"]

_SUBORDINATE = {"after", "before", "until", "without", "given"}
_EVENT_FIRST = {"after", "given"}
_THEN = {"then", "finally"}


class AssemblyError(ValueError):
    """The clauses do not make one task (a dangling 'until', a visit of nothing)."""


class PlacelessClause(AssemblyError):
    """A clause names no place and none can be taken from its neighbours ('proceed to', 'strictly off limits')."""

    def __init__(self, clause: Clause) -> None:
        super().__init__(f"could not tell which place '{clause.words}' is about")
        self.clause = clause


@dataclass(frozen=True)
class Step:
    """Reach ``target`` within ``window`` of the step before (of the start, for the first)."""

    target: Target
    window: Interval = UNBOUNDED
    dwell: float = 0.0
    """0 for a visit; N to stay N seconds; ``inf`` to stay to the end."""
    absolute: bool = False
    """Whether the window was given as a time of day ('by time 20'), not a delay."""


@dataclass
class Chain:
    """Visits in order by one crew; ``guard``: regions kept out of until the first visit."""

    steps: list[Step]
    crew: Crew | None
    guard: Target | None = None
    words: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class Avoid:
    target: Target
    window: Interval
    crew: Crew | None
    words: str


@dataclass(frozen=True)
class Recur:
    """Be in ``target`` at least once every ``period`` seconds, throughout."""

    target: Target
    period: float
    crew: Crew | None
    words: str


Item = Chain | Avoid | Recur


@dataclass
class _Unit:
    """What one main clause became, for the clauses that refer back to it."""

    clause: Clause
    placed: list[tuple[Chain, Step]] = field(default_factory=list)
    avoid: Avoid | None = None
    open_recur: bool = False
    """'no rover may go more than 4 s ...': the place to keep coming back to is in the 'without' clause."""


class _Assembler:
    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.items: list[Item] = []
        self.group: list[Chain] = []
        self.pending: list[Clause] = []
        self.last: _Unit | None = None
        self.last_main: Clause | None = None
        self.subject: tuple[Crew, int] | None = None
        self.binder: Target | None = None
        self.units: list[_Unit] = []
        self.swapped: Target | None = None
        """The place a 'there' of a permission was read as and is not ('only after the gym may you go
        there': not the gym), or the place the permission waits for: a later 'there' or 'it' read as it
        is the other place ('only after the gym may you enter the lounge, and you should enter it')."""
        self.optional: set[str] = set()
        """Places said not to be needed ('the bedrooms are not needed'): a quantified visit leaves them out."""
        self.after_event: list[tuple[Chain, Step]] = []
        """The visits the last 'after' clause put before its main clause, for a 'then' that goes on."""
        self.after_sentence = -1
        self.after_verb: Verb | None = None
        self.inserted: tuple[int, list[tuple[Chain, Step]]] | None = None
        """The visits the last 'before that' clause put before the last visit, with its sentence: a 'then'
        in that sentence goes on from them ('last, X; before that, A and then B': A, B, X)."""

    # -- driving ------------------------------------------------------------------------------
    def run(self, clauses: list[Clause]) -> list[Item]:
        clauses = _links_forward([c for c in clauses if not _only_fillers(c)])  # '(either one)', 'please ensure that': nothing to attach to
        clauses = _ordered_lists(_after_first(_by_ordinals(_attach_modifiers(clauses))))
        for k, clause in enumerate(clauses):
            following = clauses[k + 1] if k + 1 < len(clauses) else None
            self.take(clause, following)
        for clause in self.pending:
            if clause.link not in _EVENT_FIRST:
                raise AssemblyError(f"'{clause.words}' has no clause it applies to")
            self.main(replace(clause, link=None))
        for unit in self.units:
            if unit.open_recur:
                raise AssemblyError(f"'{unit.clause.words}': say where the robot must keep coming back to")
        _leave_out_optional(self.items, self.optional)
        return _simplified(self.items, one_robot=not self.scene.multi_agent)

    def take(self, clause: Clause, following: Clause | None) -> None:
        if self.swapped is not None and clause.alternative is not None and clause.target is not None \
                and set(clause.target.regions) == set(self.swapped.regions):
            clause = replace(clause, target=clause.alternative)  # '... may you go there, and go there you must'
        if clause.link == "given" and clause.crew is not None and clause.crew.kind == "same" and clause.target is not None \
                and (following is None or following.sentence != clause.sentence):
            clause = replace(clause, link=None)  # 'whoever observes gets to t1': the same robot's next visit
        if clause.binder:
            self.binder = clause.target
            return
        if clause.optional:
            if clause.target is not None:
                self.optional.update(clause.target.regions)
            return  # 'the bedroom does not need to be visited'

        if clause.is_subject_only and self._trailing_subject(clause):
            return
        if clause.is_subject_only and clause.link in _THEN and (following is None or following.sentence != clause.sentence):
            raise AssemblyError(f"'{clause.words}' names no place after 'then': say where to go next")
        if clause.is_subject_only:
            self.subject = (clause.crew, clause.sentence)  # type: ignore[assignment]
            if clause.crew.kind not in {"same", "group"}:  # type: ignore[union-attr]
                self.group = []
            return
        if clause.verb is None and clause.target is None and not clause.negated:
            return  # only filler words
        if self._extends_event(clause):
            return
        chained = self.after_event if clause.link == "after" and self.after_sentence == clause.sentence and not (
            clause.tokens and clause.tokens[0].kind in {Kind.AND, Kind.BUT}) else []  # 'M after L after E'
        self.after_event = []
        self._inherit_verb(clause)
        if clause.link in _SUBORDINATE:
            main_before = self.last if self.last and self.last.clause.sentence == clause.sentence else None
            main_follows = following is not None and following.sentence == clause.sentence and following.link is None
            right_after = main_before is not None and not main_before.clause.comma_after and not (
                main_before.clause.tokens and main_before.clause.tokens[-1].kind in {Kind.AND, Kind.BUT}) and not (
                clause.tokens and clause.tokens[0].kind in {Kind.AND, Kind.BUT})  # 'door 1 after key 1, door 2 ...'
            right_after = right_after and not clause.deadline and not any(t.kind is Kind.VERB for t in clause.tokens)
            right_after |= main_before is not None and main_before.clause.only and clause.link == "after" \
                and bool(main_before.clause.tokens) \
                and main_before.clause.tokens[-1].is_(Kind.MARK, "only")  # 'X only | after A, B'
            leading = main_before is None or clause.link == "given" or (
                clause.link == "after" and clause.comma_after and main_follows and not right_after) or (
                clause.link == "until" and main_before.avoid is None and main_follows) or (  # 'and until then, avoid X'
                clause.link == "before" and clause.runs_on and main_follows)  # 'but before going there, spend ...'

            if leading:
                self.pending.append(clause)
            else:
                self.subordinate(clause, main_before, chained)  # type: ignore[arg-type]
            return
        if self._first_after_all(clause) or self._before_the_last(clause):
            return
        self.main(self._last_stop(clause))

    def _last_stop(self, clause: Clause) -> Clause:
        """'..., and conclude at the green room' where the robot must end at its goal point: the green room
        is the last visit, after the ones before (see :meth:`_ends_elsewhere`)."""
        if not (clause.action == "end" or clause.at_end) or clause.for_good or clause.link is not None \
                or not self.group or clause.duration is not None:
            return clause
        target = self._target(clause, required=False)
        return replace(clause, link="then") if target is not None and self._ends_elsewhere(target) else clause

    def _before_the_last(self, clause: Clause) -> bool:
        """'Visit the larger blue room, and before that, the smaller one': a visit right before the last."""
        last = self.last
        trailing = clause.link is None and "beforehand" in clause.tails and self.binder is None  # 'B; A beforehand'
        if (clause.link != "beforehand" and not trailing) or last is None or not last.placed or clause.negated or \
                clause.action not in {"visit", "stay", None} or any(c.guard is not None for c, _ in last.placed):
            return False
        step = self._step(clause)
        for chain, placed in last.placed:
            chain.steps.insert(chain.steps.index(placed), step)
            chain.words.insert(0, clause.words)
        self.last_main = clause
        self.last = _Unit(clause, [(chain, step) for chain, _ in last.placed])
        self.inserted = (clause.sentence, self.last.placed)
        return True

    def _first_after_all(self, clause: Clause) -> bool:
        """'Go to the lounge, but first visit the gym' / '..., but visit the gym first': a visit
        marked first after a visit of the same sentence comes before that visit's chain."""
        last = self.last
        if self.binder is not None or not (clause.link == "first" or (clause.link is None and "first" in clause.tails)) or last is None \
                or last.clause.sentence != clause.sentence or not last.placed or clause.negated \
                or clause.action not in {"visit", "stay", None} or clause.crew is not None:
            return False
        chains = [chain for chain, _ in last.placed]
        if any(chain.guard is not None or chain.steps[0].absolute for chain in chains):
            return False
        step = self._step(clause)
        for chain in chains:
            chain.steps.insert(0, step)
            chain.words.insert(0, clause.words)
        self.last_main = clause
        return True

    def _extends_event(self, clause: Clause) -> bool:
        """'Go to C, but only after you have visited A and then B': a verbless 'then B' right after an
        'after' clause continues that clause's visits, before C."""
        if not self.after_event or clause.link != "then" or clause.verb is not None or clause.crew is not None \
                or clause.negated or self.after_sentence != clause.sentence:
            return False
        clause.verb = self.after_verb
        step = self._step(clause)
        extended = []
        for chain, event in self.after_event:
            if chain.steps.index(event) == 0 and chain.guard is not None:
                chain.guard = None  # 'only after A and then B': the list is the order; one until cannot wait for B
            chain.steps.insert(chain.steps.index(event) + 1, step)
            chain.words.append(clause.words)
            extended.append((chain, step))
        self.after_event = extended
        return True

    def _trailing_subject(self, clause: Clause) -> bool:
        """'observe every spot (some rover each), ...': a quantified subject after a clause is that clause's."""
        last = self.last
        crew = clause.crew
        if last is None or last.clause.sentence != clause.sentence or last.clause.crew is not None \
                or not last.placed or crew is None or crew.kind not in {"some", "every"}:
            return False
        for chain, _ in last.placed:
            chain.crew = crew
        return True

    def _inherit_verb(self, clause: Clause) -> None:
        """'door 2 until key 2' after 'do not enter door 1 until key 1' is 'do not enter door 2', and 'as must
        g2' after 'g1 must hold some robot permanently' holds g2 permanently too; a stay said with its time is
        not ('stay there 3 s, and you need key 2 before door 2'); a clause with a time after an avoidance is
        refused ('avoid the kitchen, and the gym for 3 s': a stay there, or an avoidance for 3 s?)."""
        if clause.verb is not None or clause.link is not None or clause.at_end:
            return
        previous = self.last_main
        if previous is not None and previous.action == "stay" and previous.duration is not None and clause.duration is None:
            return
        if previous is None or previous.sentence != clause.sentence:
            return
        if clause.duration is not None and (previous.negated or previous.action == "avoid"):
            raise AssemblyError(f"'{clause.words}' has a time but no verb, after an avoidance: "
                                "say 'stay in ... for N s' or 'avoid ... for N s'")
        if previous.verb is not None:
            clause.verb, clause.negated = previous.verb, previous.negated or clause.negated
        clause.for_good = clause.for_good or (previous.for_good and not previous.negated)  # 'g1 for good, as must g2'

    # -- main clauses -------------------------------------------------------------------------
    def main(self, clause: Clause) -> None:
        self.last_main = clause
        previous = self.last
        unit = _Unit(clause)
        self.units.append(unit)
        permits: list[Clause] = []
        if clause.longest is not None and not clause.negated and clause.duration is None:
            clause.duration = clause.longest  # 'stay for more than 5 s'
        if self._recurring(clause):
            unit.open_recur = not self._add_recur(clause)
        elif self._avoiding(clause):
            unit.avoid = self._add_avoid(clause)
        elif self._is_reference(clause):
            return
        else:
            target = self._target(clause, required=False)
            permits = [sub for sub in self.pending if sub.link == "after" and (
                sub.only or (clause.may and clause.only) or (target is not None and self._is_passage(target)))]
            self.pending = [sub for sub in self.pending if sub not in permits]  # 'only after X may you enter Y'
            unit.placed = self._place(clause)
            self.pending.extend(permits)
        self.last = unit
        waiting, self.pending = self.pending, []
        for sub in waiting:
            if sub.link not in _EVENT_FIRST or sub in permits:
                self.subordinate(sub, unit)
        if "beforehand" in clause.tails or ("first" in clause.tails | {clause.link} and self.binder is not None):
            self._beforehand(unit, previous)  # 'for every door, pick up its key first'
        if "until_then" in clause.tails:
            self._until_then(unit, previous)

    def _until_then(self, unit: _Unit, previous: _Unit | None) -> None:
        """'Go to the gym, and stay out of the kitchen until then': kept out until the visit said before;
        'visit X, but only once you have been to Y, and stay out of it until then': 'it' is X, until Y."""
        clause = unit.clause
        if unit.avoid is None:
            raise AssemblyError(f"'{clause.words}': 'until then' needs something to stay out of")
        if previous is None or not previous.placed:
            raise AssemblyError(f"'{clause.words}': nothing comes before it to wait for")
        chain, step = previous.placed[-1]
        blocked = unit.avoid.target
        if clause.alternative is not None or set(step.target.regions) & set(blocked.regions):
            if clause.alternative is not None:
                blocked = step.target  # the pronoun is the place the clause before is about
            index = chain.steps.index(step) if step in chain.steps else 0
            if index == 0:
                raise AssemblyError(f"'{clause.words}': it would stay out of a place until it has been visited")
            step = chain.steps[index - 1]
        crew = unit.avoid.crew if clause.crew is not None else chain.crew  # 'rover 1 ..., and keep out of o2 until then'
        self._drop(unit)
        self._guard(blocked, step, crew, f"{previous.clause.words} {clause.words}")


    def _recurring(self, clause: Clause) -> bool:
        if clause.longest is not None and clause.negated:
            if clause.action == "avoid" or clause.target is None:
                return True  # 'never stay away from a charger for more than 4 s'; '... go 4 s without ...'
            raise AssemblyError(f"'{clause.words}': a longest stay cannot be said yet; "
                                "say how long to stay ('stay for N seconds') or what to avoid")
        if clause.period is not None:
            return True  # 'every 4 s'

        if clause.deadline is None or clause.negated:
            return False
        verb = clause.verb
        if verb is not None and verb.recurrent or clause.always:
            return True
        target = self._target(clause, required=False)
        return target is not None and self._all_match(target, RECURRENT_CONCEPTS)

    def _add_recur(self, clause: Clause, target: Target | None = None, words: str = "") -> bool:
        """Add the recurring visit; False when its place is still to come (in a 'without' clause)."""
        period = next(p for p in (clause.period, clause.longest, clause.deadline and clause.deadline.hi)
                      if p is not None)
        target = target or self._target(clause, required=clause.longest is None)
        if target is None:
            return False
        crew = self._crew(clause, default="every")
        self.items.append(Recur(target, period, crew, words or clause.words))
        return True

    def _avoiding(self, clause: Clause) -> bool:
        action = clause.action
        if action in {"avoid", "lock"}:
            if clause.negated:
                raise AssemblyError(f"'{clause.words}': not avoiding is not a task; say where to go")
            return True
        return clause.negated or self._obstacles_only(clause)

    def _obstacles_only(self, clause: Clause) -> bool:
        """'..., walls: hands off', 'no bumping, the walls': a clause with no verb of its own that names only
        obstacles asks to keep clear of them (no instruction asks to enter one)."""
        if clause.verb is not None or clause.link is not None or clause.duration is not None or clause.deadline:
            return False
        target = self._target(clause, required=False)
        return target is not None and bool(target.regions) and all(
            p.region.obstacle for p in self.scene.places_named(target.regions))

    def _add_avoid(self, clause: Clause) -> Avoid:
        window = Interval(0.0, clause.duration) if clause.duration is not None else UNBOUNDED
        avoid = Avoid(self._target(clause), window, self._crew(clause, default="every"), clause.words)
        self.items.append(avoid)
        return avoid

    def _is_reference(self, clause: Clause) -> bool:
        """'each visit (followed by ...)': a word for visits already asked for."""
        return clause.target is None and clause.crew == Crew("group") and clause.verb is not None and \
            clause.verb.concept is None and clause.deadline is None and clause.duration is None

    def _place(self, clause: Clause) -> list[tuple[Chain, Step]]:
        """Put the clause's visit where its connective says; return where it went; 'then Y (not
        before)' also keeps the robot out of Y until the visit before."""
        if clause.source is not None:  # 'bring X to Y': X, then Y, by whoever fetched X
            fetched = self._place_visit(replace(clause, target=clause.source, source=None))
            clause = replace(clause, source=None, link="then", deadline=None, tails=clause.tails - {"first"})
            step = self._step(clause)
            placed = [self._append(chain, step, clause) for chain, _ in fetched]
            self.group = [chain for chain, _ in placed]
        else:
            placed = self._place_visit(clause)
        if "not_before" in clause.tails:
            for chain, step in placed:
                if chain.steps.index(step) != 1 or chain.guard is not None:
                    raise AssemblyError(f"'{clause.words}': say 'do not enter Y until X' for the order to keep")
                chain.guard = step.target
        return placed

    def _place_visit(self, clause: Clause) -> list[tuple[Chain, Step]]:
        if self._merges_stay(clause):
            return self._extend_stay(clause)
        step = self._step(clause)
        crew = self._crew(clause, default="some")
        after = [sub for sub in self.pending if sub.link in _EVENT_FIRST]
        if after and after[-1].crew is not None and after[-1].crew.kind == "named" and (
                clause.crew is None or clause.crew.kind in {"same", "group"}):
            crew = after[-1].crew  # 'after robot 1 fetches X, it returns to Y'
        if after:
            event = self._event_step(after[-1])
            chains = self._chains_ending_with(event.target)
            for chain in chains:
                chain.words.append(after[-1].words)
            chains = chains or [self._new_chain(event, crew, after[-1])]
            self.group = chains
            return [self._append(chain, step, clause) for chain in chains]
        link = clause.link or ("then" if clause.tails & _THEN else None)
        if link is None and clause.deadline is not None and _says_that_robot(clause) and self.group:
            link = "then"  # '..., and that that rover reaches t1 within 2 s': within 2 s of what it did
        follows = clause.verb is not None and clause.verb.follow_up and self.group and link != "while"
        joins_group = clause.crew is not None and clause.crew.kind in {"group", "same"} and self.group
        if clause.crew == Crew("group") and self.group:
            self.group = self._named_run() or self.group  # 'robot 1 ...; robot 2 .... Afterwards, both ...'
        if link in _THEN and self.inserted is not None and self.inserted[0] == clause.sentence:
            placed = [(chain, step) for chain, _ in self.inserted[1]]
            for (chain, before), (_, new) in zip(self.inserted[1], placed):
                chain.steps.insert(chain.steps.index(before) + 1, new)  # 'before that, A and then B'
                chain.words.append(clause.words)
            self.inserted = (clause.sentence, placed)
            return placed
        if crew == Crew("every") and link in _THEN and (run := self._named_run()) \
                and {chain.crew.name for chain in run} == set(self.scene.scenario.agent_names):  # type: ignore[union-attr]
            self.group = run  # 'robot 1 fetches X; robot 2 fetches Y. Then each robot goes to Z': each goes on
            return [self._append(chain, step, clause) for chain in run]
        if (link in _THEN or follows or joins_group) and self.group and self._same_crew(crew, clause):
            return [self._append(chain, step, clause) for chain in self.group]
        if _says_that_robot(clause) and not self.group:
            raise AssemblyError(f"'{clause.words}': 'that robot' names no robot said before it with a task; "
                                "say which robot does it")
        chain = self._new_chain(step, crew, clause)
        parallel = (link in {None, "while"} and self.last is not None and self.last.placed and
                    self.last.clause.sentence == clause.sentence and self.last.clause.link in {None, "first"})
        self.group = [*self.group, chain] if parallel else [chain]
        return [(chain, step)]

    def _named_run(self) -> list[Chain]:
        """The chains of the last robots named one after another ('robot 1 fetches X; robot 2 fetches Y'),
        when the group is the last of them: what 'they' / 'both' / 'each of you' go on from."""
        run: list[Chain] = []
        for item in reversed(self.items):
            if not isinstance(item, Chain) or item.crew is None or item.crew.kind != "named" \
                    or any(c.crew == item.crew for c in run):
                break
            run.insert(0, item)
        return run if len(run) > 1 and all(c in run for c in self.group) else []

    def _same_crew(self, crew: Crew | None, clause: Clause) -> bool:
        """A named robot that is not the group's starts its own chain."""
        if clause.crew is None or clause.crew.kind != "named":
            return True
        return all(chain.crew == clause.crew for chain in self.group)

    def _new_chain(self, step: Step, crew: Crew | None, clause: Clause) -> Chain:
        chain = Chain([step], crew, words=[clause.words])
        self.items.append(chain)
        return chain

    def _append(self, chain: Chain, step: Step, clause: Clause) -> tuple[Chain, Step]:
        if step.absolute and step.window.is_bounded and chain.steps:
            raise AssemblyError(f"'{clause.words}': a time of day after an earlier visit cannot be said in STL; "
                                "say 'within N seconds' of the visit before")
        if chain.steps and chain.steps[-1] == step:
            if clause.alternative is None or clause.link not in _THEN:
                return chain, step
            step = replace(step, target=clause.alternative)  # 'then go there': not the place just visited
        elif clause.alternative is not None and clause.link in _THEN and len(chain.steps) >= 2 \
                and chain.steps[-2] == step and chain.steps[-1] == replace(step, target=clause.alternative):
            return chain, chain.steps[-1]  # 'A before B: B is off limits until A, and then enter it': B, said again
        chain.steps.append(step)
        chain.words.append(clause.words)
        return chain, step

    def _stay_hosts(self) -> list[tuple[Chain, int]]:
        """Where a stay said right after a visit goes: the visit the last main clause placed, also where
        a 'before' clause has put its visit after it ('before the bedroom, go to X and stay there 5 s'),
        else the last step of each chain of the group."""
        placed = self.last.placed if self.last is not None else []
        hosts = [(chain, k) for chain, step in placed for k, s in enumerate(chain.steps) if s is step]
        inserted_after = any(k < len(chain.steps) - 1 for chain, k in hosts)
        if inserted_after and len(hosts) == len(placed) and all(any(chain is g for g in self.group) for chain, _ in placed):
            return hosts
        return [(chain, len(chain.steps) - 1) for chain in self.group]

    def _merges_stay(self, clause: Clause) -> bool:
        if clause.action != "stay" or not self.group or clause.link in {"first"}:
            return False
        hosts = self._stay_hosts()
        if not hosts:
            return False
        chain, k = hosts[-1]
        last = chain.steps[k].target
        return clause.target is None or clause.target == last or set(clause.target.regions) == set(last.regions)

    def _extend_stay(self, clause: Clause) -> list[tuple[Chain, Step]]:
        """The stay said on the visits it follows; where it names one of them ('enter key 2, go to goal 2
        and spend 3 s there'), on that one only."""
        dwell = clause.duration if clause.duration is not None else float("inf")
        placed = []
        hosts = self._stay_hosts()
        named = [(chain, k) for chain, k in hosts
                 if clause.target is not None and set(chain.steps[k].target.regions) == set(clause.target.regions)]
        for chain, k in named or hosts:
            step = replace(chain.steps[k], dwell=max(dwell, chain.steps[k].dwell))
            chain.steps[k] = step
            chain.words.append(clause.words)
            placed.append((chain, step))
        return placed

    def _step(self, clause: Clause) -> Step:
        window, absolute = UNBOUNDED, False
        if clause.deadline is not None:
            window, absolute = Interval(clause.deadline.lo, clause.deadline.hi), clause.deadline.absolute
        target = self._target(clause)
        if clause.duration is not None and clause.action != "avoid":
            dwell = clause.duration
        elif (clause.action == "end" or clause.at_end) and not clause.for_good and self._ends_elsewhere(target):
            dwell = 0.0  # 'conclude at the green room' where the robot must end at its goal point: the last visit
        elif clause.action in {"end", "stay"} or clause.at_end or clause.for_good:
            dwell = float("inf")
        else:
            dwell = 0.0
        return Step(target, window, dwell, absolute)

    def _ends_elsewhere(self, target: Target) -> bool:
        """Whether every robot must end at a goal point of its own that none of ``target``'s regions holds:
        then 'end in R' cannot mean staying in R to the end."""
        agents = self.scene.scenario.agents
        places = self.scene.places_named(target.regions)
        return bool(agents) and all(a.goal is not None and not any(p.region.shape.contains(a.goal) for p in places)
                                    for a in agents)

    def _event_step(self, clause: Clause) -> Step:
        return self._step(replace(clause, at_end=False))

    def _chains_ending_with(self, target: Target) -> list[Chain]:
        """Chains whose last visit is to (a part of) ``target``: 'once you have been there'."""
        candidates = self.group + [c for c in self.items if isinstance(c, Chain) and c not in self.group]
        return [c for c in candidates if c.steps and _overlaps(c.steps[-1].target, target)]

    # -- subordinate clauses ------------------------------------------------------------------
    def subordinate(self, sub: Clause, main: _Unit, chained: Sequence[tuple[Chain, Step]] = ()) -> None:
        """Resolve 'after/before/until/without' ``sub`` against its main clause (an 'after' right after
        another, ``chained``, against that one's event: 'M after L after E' is E, L, M)."""
        words = f"{main.clause.words} {sub.words}"
        if sub.negated and sub.link != "until":
            raise AssemblyError(f"'{words}': a negated clause cannot be a moment to wait for; say what must happen first")
        event = self._event_step(sub)
        if sub.link == "until":
            if main.avoid is None:
                raise AssemblyError(f"'{words}': 'until' needs something to stay out of before it")
            if sub.alternative is not None and set(event.target.regions) == set(main.avoid.target.regions):
                event = replace(event, target=sub.alternative)  # 'not X till you have done that': not X itself
            if set(event.target.regions) == set(main.avoid.target.regions):
                raise AssemblyError(f"'{words}': it says to stay out of a place until it has been visited; "
                                    "say which other place to wait for")
            self._drop(main)
            self._guard(main.avoid.target, event, main.avoid.crew, words)
        elif sub.link == "without":
            if main.open_recur:
                main.open_recur = not self._add_recur(main.clause, event.target, words)
            elif main.avoid is not None and not self._all_obstacles(event.target):
                self._drop(main)
                self._guard(main.avoid.target, event, main.avoid.crew, words)
            elif any(isinstance(item, Recur) and _same_places(item.target, event.target) for item in self.items):
                pass  # 'keep charging, never more than 4 s without hitting a charger': the recharge said again
            else:  # '... without touching walls': walls are avoided anyway
                self.items.append(Avoid(event.target, UNBOUNDED, self._crew(sub, default="every"), sub.words))
        elif sub.link == "before":
            self._before(sub, event, main, words)
        else:
            self._after(sub, event, main, words, chained)

    def _before(self, sub: Clause, event: Step, main: _Unit, words: str) -> None:
        if main.avoid is not None:
            self._drop(main)
            self._guard(main.avoid.target, event, main.avoid.crew, words)
        elif self._is_passage(event.target) or sub.action == "pass" or sub.may:  # 'before you may enter X, visit Y' 
            placed = list(main.placed)
            self._drop(main)
            for chain, step in placed:
                self._guard(event.target, step, chain.crew, words)
        else:
            for chain, step in main.placed:
                if self._split_pairs(chain, step, event, words, event_after=True):
                    continue
                index = chain.steps.index(step) + 1
                chain.steps.insert(index, event)
                chain.words.append(sub.words)
                if sub.strict:
                    self._guard(event.target, step, chain.crew, words)

    def _lift(self, target: Target, crew: Crew | None) -> None:
        """'Avoid the living room; only after the gym may you go there': the permission lifts the
        avoidance for good of that place said before it (what is left of it is the guard)."""
        for item in [i for i in self.items if isinstance(i, Avoid) and i.window == UNBOUNDED and i.crew == crew]:
            if set(item.target.regions) == set(target.regions):
                self.items.remove(item)

    def _after(self, sub: Clause, event: Step, main: _Unit, words: str, chained: Sequence[tuple[Chain, Step]] = ()) -> None:
        """'B after A' is A then B; 'B only after A' also keeps B out until A; 'may B only after A' only that;
        'B after A after C' puts C before A (``chained``: where the 'after A' went)."""
        clause = main.clause
        if main.avoid is not None and self._is_passage(main.avoid.target):
            self._drop(main)  # 'no door before its key (door 1 only after key 1)': a door is kept shut until then
            self._guard(main.avoid.target, event, main.avoid.crew, words)
            return
        if main.avoid is not None:
            raise AssemblyError(f"'{words}': say until when to stay out ('do not enter X until Y')")
        if clause.may and (clause.only or sub.only) or self._is_passage(self._target(clause)):
            # 'you may use door 2 only after key 2', 'each door after its key': a permission, not a visit;
            # 'once there, you may proceed to B' without 'only' asks for B, politely
            target, crew = self._target(clause), self._crew(clause, default="some")
            if clause.alternative is not None and set(target.regions) == set(event.target.regions):
                self.swapped, target = target, clause.alternative  # 'only after the gym may you go there': not the gym
            else:
                self.swapped = event.target  # '... may you enter the lounge, and then you should enter it': the lounge
            self._drop(main)
            self._lift(target, crew)
            self._guard(target, event, crew, words)
            return
        inserted = []
        for chain, step in chained or main.placed:
            if self._split_pairs(chain, step, event, words, event_after=False) or self._follow_earlier(
                    chain, step, event, sub.words):
                continue
            chain.steps.insert(chain.steps.index(step), event)
            chain.words.insert(0, sub.words)
            inserted.append((chain, event))
            if clause.only or sub.only:
                self._guard(step.target, event, chain.crew, words)
        if not sub.comma_after:  # 'B after A, then C' goes on from B; 'B after A and then C' from A
            self.after_event, self.after_sentence, self.after_verb = inserted, sub.sentence, sub.verb

    def _follow_earlier(self, chain: Chain, step: Step, event: Step, words: str) -> bool:
        """'observe every spot, ..., transmit within 2 s after observing': the visit continues the
        chains that already end with the event, rather than starting a chain with another such event."""
        index = chain.steps.index(step)
        if index > 0 and _overlaps(chain.steps[index - 1].target, event.target) and not event.window.is_bounded:
            return True  # it already follows that event
        if _restates_pair(chain.steps[:index], step, event):
            chain.steps.remove(step)  # 'the gym before the living room; then, having been to the gym, the living room'
            return True
        if chain.steps != [step] or chain.guard is not None or event.window.is_bounded or event.dwell:
            return False
        earlier = [c for c in self._chains_ending_with(event.target) if c is not chain]
        if not earlier:
            return False
        self.items.remove(chain)
        for other in earlier:
            other.steps.append(step)
            other.words.append(words)
        self.group = earlier
        return True

    def _split_pairs(self, chain: Chain, step: Step, event: Step, words: str, event_after: bool) -> bool:
        """'each key before its goal': one chain per numbered pair instead of every key before every goal."""
        if not (step.target.paired or event.target.paired):
            return False
        if chain.steps != [step] or chain.guard is not None:
            raise AssemblyError(f"'{words}': say the numbered pairs in a sentence of their own")
        self.items.remove(chain)
        made = []
        for own, partner in self._pairs(step.target, event.target):
            steps = [replace(step, target=own), replace(event, target=partner)]
            made.append(Chain(steps if event_after else steps[::-1], chain.crew, words=[words]))
        self.items.extend(made)
        self.group = made
        return True

    def _beforehand(self, unit: _Unit, previous: _Unit | None) -> None:
        """'For each door, pick up its key beforehand'; 'without entering X beforehand'; 'get key 2, no
        door 2 before it' (no later visit of door 2: the visit said just before is what to wait for)."""
        clause = unit.clause
        if self.binder is not None and unit.placed:
            event = Step(self.binder)
            self._before(replace(clause, link="before"), event, unit, clause.words)
        elif unit.avoid is not None and self._guarded(unit.avoid):
            self._drop(unit)  # 'key 2 before door 2, no going through that door early': the guard said again
        elif unit.avoid is not None:
            release = self._step_before(unit.avoid.target)
            if release is None and previous is not None and previous.placed:
                release = previous.placed[-1][1]
                if set(release.target.regions) & set(unit.avoid.target.regions):
                    release = None  # 'visit X, and avoid X before': nothing else to wait for
            if release is None:
                raise AssemblyError(f"'{clause.words}': nothing comes before it to wait for")
            self._drop(unit)
            self._guard(unit.avoid.target, release, unit.avoid.crew, clause.words)

    def _guarded(self, avoid: Avoid) -> bool:
        """Whether a chain already keeps the same crew out of the same places until its first visit."""
        return any(isinstance(chain, Chain) and _guards(chain, avoid) for chain in self.items)

    def _step_before(self, target: Target) -> Step | None:
        for chain in self.items:
            if isinstance(chain, Chain):
                for k, step in enumerate(chain.steps[1:], 1):
                    if set(step.target.regions) == set(target.regions):
                        return chain.steps[k - 1]
        return None

    def _guard(self, blocked: Target, release: Step, crew: Crew | None, words: str) -> None:
        """not_enter(blocked) until release, per numbered pair when one side says 'its'/'matching'."""
        made = []
        for blocked_part, release_part in self._pairs(blocked, release.target):
            step = replace(release, target=release_part)
            chain = self._fold(blocked_part, step, crew)
            if chain is None:
                chain = Chain([step], crew, blocked_part, [words])
                self.items.append(chain)
            made.append(chain)
        self.group = made

    def _fold(self, blocked: Target, release: Step, crew: Crew | None) -> Chain | None:
        """A chain that already starts with the release visit takes the guard (same meaning, one until)."""
        for chain in self.items:
            if isinstance(chain, Chain) and chain.guard is None and chain.crew == crew and chain.steps \
                    and chain.steps[0].target.regions == release.target.regions and not release.window.is_bounded:
                chain.guard = blocked
                return chain
        return None

    def _pairs(self, blocked: Target, release: Target) -> list[tuple[Target, Target]]:
        numbers = {p.name: p.number for p in self.scene.places}
        if not (blocked.paired or release.paired or self._bare_numbered_kinds(blocked, release, numbers)):
            return [(blocked, release)]
        by_number = {numbers[name]: name for name in release.regions}
        pairs = []
        for name in blocked.regions:
            partner = by_number.get(numbers[name])
            if partner is None:
                raise AssemblyError(f"'{release.words}': no region has the number of {name}")
            pairs.append((Target.of([name], "all", name), Target.of([partner], "all", partner)))
        return pairs

    @staticmethod
    def _bare_numbered_kinds(blocked: Target, release: Target, numbers: dict[str, int | None]) -> bool:
        """'keys before doors': two bare plurals of kinds numbered alike (no 'all', 'each' or 'any') go
        by number, as 'each key before its door' does; 'no door until all the keys' does not."""
        def bare(target: Target) -> bool:
            return target.mode == "all" and len(target.regions) > 1 and not _QUANTIFIED.search(target.words)
        found = [{numbers[name] for name in target.regions} for target in (blocked, release)]
        return bare(blocked) and bare(release) and None not in found[0] and found[0] == found[1]

    def _drop(self, unit: _Unit) -> None:
        """Take back what a main clause added (it became part of a guard)."""
        if unit.avoid is not None and unit.avoid in self.items:
            self.items.remove(unit.avoid)
        for chain, step in unit.placed:
            if step in chain.steps:
                chain.steps.remove(step)
            if not chain.steps and chain in self.items:
                self.items.remove(chain)
                self.group = [c for c in self.group if c is not chain]
        unit.placed = []

    # -- helpers ------------------------------------------------------------------------------
    def _target(self, clause: Clause, required: bool = True) -> Target:
        if clause.target is not None:
            return clause.target
        concept = clause.verb.concept if clause.verb else None
        if concept is not None:
            names = [p.name for p in self.scene.places if self.scene.match(p, concept) != NO_MATCH]
            if names:
                return Target.of(names, "any", concept)
        if self.group and clause.action in {"stay", "end"}:
            return self.group[-1].steps[-1].target
        if not required:
            return None  # type: ignore[return-value]
        raise PlacelessClause(clause)

    def _crew(self, clause: Clause, default: str) -> Crew | None:
        if not self.scene.multi_agent:
            return None
        crew = clause.crew
        if crew is None and self.subject is not None and self.subject[1] == clause.sentence:
            crew = self.subject[0]
        if crew is None and self.last is not None and _shares_subject(self.last.clause, clause):
            crew = self.last.clause.crew  # 'robot 1 picks up ingredient 1 and goes to the cooking room'
        if crew is not None and crew.kind == "team":
            crew = Crew(default)
        if crew is None or crew.kind in {"same", "group"}:
            crew = self.group[-1].crew if self.group and crew is not None else Crew(default)
        return crew

    def _all_match(self, target: Target, concepts: frozenset[str]) -> bool:
        return self.scene.all_of(target.regions, concepts)

    def _all_obstacles(self, target: Target) -> bool:
        places = {p.name: p for p in self.scene.places}
        return all(places[name].region.obstacle for name in target.regions)

    def _is_passage(self, target: Target) -> bool:
        return self._all_match(target, PASSAGE_CONCEPTS)


_QUANTIFIED = re.compile(r"\b(?:all|every|each|any|both)\b")


def _shares_subject(before: Clause, clause: Clause) -> bool:
    """Whether ``clause`` is a verb phrase with no subject of its own right after a named robot's clause
    of the same sentence ('robot 1 picks up X | and goes to Y'): that robot does it too."""
    first = next((t for t in clause.tokens if t.kind not in {Kind.FILLER, Kind.AND, Kind.MARK}), None)
    return before.crew is not None and before.crew.kind == "named" and before.sentence == clause.sentence \
        and first is not None and first.kind is Kind.VERB


def _links_forward(clauses: list[Clause]) -> list[Clause]:
    """'second, that after that, | the dining room be reached': a clause of nothing but 'then' gives its
    link to the clause after it in its sentence."""
    out: list[Clause] = []
    given: Clause | None = None
    for clause in clauses:
        if given is not None and given.sentence == clause.sentence and clause.link is None:
            clause = replace(clause, link=given.link, tails=clause.tails | given.tails)
        elif given is not None:
            out.append(given)
        given = None
        if clause.verb is None and clause.target is None and clause.crew is None and not clause.negated \
                and clause.link in _THEN and not clause.deadline and not clause.duration:
            given = clause
        else:
            out.append(clause)
    return out if given is None else [*out, given]


def _only_fillers(clause: Clause) -> bool:
    return clause.verb is None and clause.target is None and clause.crew is None and not clause.negated \
        and clause.link is None and not clause.tails and not clause.is_modifier_only and not clause.binder \
        and not clause.optional and not clause.in_order and not clause.only and not clause.may


def _free(step: Step) -> bool:
    return not step.window.is_bounded and not step.absolute


def _guards(chain: Chain, avoid: Avoid) -> bool:
    """Whether ``chain`` keeps ``avoid``'s crew out of ``avoid``'s places until its first visit."""
    return chain.guard is not None and chain.crew == avoid.crew and set(chain.guard.regions) == set(avoid.target.regions)


def _leave_out_optional(items: list[Item], optional: set[str]) -> None:
    """'Visit every room; the bedrooms and the restrooms are not needed': a visit of every place of a
    kind, said by a quantifier rather than a list, leaves out the places said not to be needed."""
    for chain in (item for item in items if isinstance(item, Chain)):
        target = chain.steps[0].target
        kept = [name for name in target.regions if name not in optional]
        if len(chain.steps) == 1 and target.mode == "all" and not target.listed and len(target.regions) > 1 \
                and optional & set(target.regions) and kept:
            chain.steps[0] = replace(chain.steps[0], target=Target.of(kept, "all", target.words))


def _simplified(items: list[Item], one_robot: bool) -> list[Item]:
    """Exact simplifications of chains said twice ('gym before living room, living room only after
    gym'): a guard waiting for one visit takes the chain that starts with the place it keeps out of
    (F(B ...) and not B until A is not B until (A and F(B ...)), the places being apart); a chain
    that repeats another's visits, or a single visit another chain already makes, is dropped."""
    chains = [item for item in items if isinstance(item, Chain)]
    for chain in chains:
        if chain.guard is not None and len(chain.steps) == 1 and not chain.steps[0].dwell \
                and len(chain.guard.regions) == 1 and chain.guard.regions == chain.steps[0].target.regions:
            chain.guard = None  # not X until X is X at some time ('collect each key so that no key ... before it')
    for guarded in chains:
        if guarded.guard is None or len(guarded.steps) != 1 or not _free(guarded.steps[0]) or guarded.steps[0].dwell:
            continue
        for other in chains:
            if other is guarded or other not in items or other.guard is not None or other.crew != guarded.crew \
                    or not _free(other.steps[0]):
                continue
            if set(other.steps[0].target.regions) == set(guarded.guard.regions):
                guarded.steps.extend(other.steps)  # F(B ...) and not B until A
                guarded.words.extend(other.words)
                items.remove(other)
                break
            if other.steps[0] == guarded.steps[0]:
                other.guard = guarded.guard  # F(A ...) and not B until A: not B until (A ...)
                other.words.extend(guarded.words)
                items.remove(guarded)
                break
    for chain in chains:
        _one_visit_said_twice(chain)
    _join_at_shared_visit(items, chains, one_robot)
    _avoid_until_revisited(items, chains)
    _follow_each(items, chains)
    _timed_once(items, chains)
    kept: list[Item] = []
    for item in items:
        others = [other for other in kept + items[items.index(item) + 1:] if isinstance(other, Chain) and other is not item]
        if isinstance(item, Chain) and (any(_implied(item, other) for other in others) or _covered(item, others)
                                        or _made_by_named(item, others)
                                        or any(_recurs(item, other) for other in items if isinstance(other, Recur))):
            continue
        kept.append(item)
    return kept


def _one_visit_said_twice(chain: Chain) -> None:
    """'The gym first. After the gym, the living room': a visit right after a visit of the same places,
    with no time of its own, is the same visit said again (exactly: F (A & F A) is F A); so is a visit
    right before a stay there ('once the gym is reached, stay there 5 s': F (A & F (G A ...)) is
    F (G A ...))."""
    steps = [chain.steps[0]]
    for step in chain.steps[1:]:
        last = steps[-1]
        if _same_places(step.target, last.target) and _free(step) and not step.dwell:
            continue
        if _same_places(step.target, last.target) and _free(step) and _free(last) and not last.dwell:
            steps[-1] = step
            continue
        steps.append(step)
    chain.steps[:] = steps


def _join_at_shared_visit(items: list[Item], chains: list[Chain], one_robot: bool) -> None:
    """'The gym before the living room, and the living room before the bedroom': two orders that share
    a visit, the last of one and the first of the other, untimed, are one route through that visit
    (F(A & F(B & F C)), the reading the words mean, where F(A & F B) & F(B & F C) would let B be
    visited twice).  Only where one robot makes both: for one robot of the scene, or a named one."""
    for first in chains:
        for second in chains:
            if first is second or first not in items or second not in items or second.guard is not None:
                continue
            same_robot = first.crew == second.crew and (one_robot or (first.crew is not None and first.crew.kind == "named"))
            shared, start = first.steps[-1], second.steps[0]
            if same_robot and len(second.steps) > 1 and _same_places(shared.target, start.target) \
                    and _free(shared) and _free(start) and not shared.dwell and not start.dwell:
                first.steps.extend(second.steps[1:])
                first.words.extend(second.words)
                items.remove(second)


def _avoid_until_revisited(items: list[Item], chains: list[Chain]) -> None:
    """'The gym first, avoiding the living room; then the living room': an avoidance for good of the
    place the chain's second visit goes to lasts until the first visit (a guard), as the words
    around it say; read for good, it would clash with the visit.  So does one beside a chain of that
    place alone when the only other chain is one visit ('the gym, no living room on the way; the living
    room': not the living room until the gym, then the living room); and one of the place a chain
    already keeps out of until its first visit, and visits later, is that guard said again."""
    for avoid in [item for item in items if isinstance(item, Avoid) and item.window == UNBOUNDED]:
        blocked = set(avoid.target.regions)
        live = [chain for chain in chains if chain in items and chain.crew == avoid.crew]
        for chain in live:
            if _guards(chain, avoid) and any(set(step.target.regions) == blocked for step in chain.steps[1:]):
                chain.words.append(avoid.words)  # 'not X until A, then X; never X': the guard again
                items.remove(avoid)
                break
            if chain.guard is None and len(chain.steps) >= 2 and not blocked & set(chain.steps[0].target.regions) \
                    and blocked == set(chain.steps[1].target.regions):
                chain.guard = avoid.target
                chain.words.append(avoid.words)
                items.remove(avoid)
                break
        else:
            _avoid_until_the_other_visit(items, avoid, live)


_ON_THE_WAY_WORDS = re.compile(r"\b(?:on the way|along the way|en route|yet|before|beforehand|while|whilst|meanwhile"
                         r"|to get there|getting there|as you go)\b")
"""Words of an avoidance that say it lasts while the robot is on its way somewhere ('no living room on
the way', 'before this not enter the living room')."""


def _avoid_until_the_other_visit(items: list[Item], avoid: Avoid, chains: list[Chain]) -> None:
    """An avoidance for good, said with words of being on the way (:data:`_ON_THE_WAY_WORDS`), beside exactly
    two chains of one free visit each, first one elsewhere and then one of the avoided place: not that
    place until the other visit, then that place."""
    if not _ON_THE_WAY_WORDS.search(avoid.words) or len(chains) != 2 or len([c for c in items if isinstance(c, Chain)]) != 2 \
            or not all(c.guard is None and len(c.steps) == 1 and _free(c.steps[0]) and not c.steps[0].dwell for c in chains):
        return
    blocked = set(avoid.target.regions)
    released = [c for c in chains if not blocked & set(c.steps[0].target.regions)]
    revisit = [c for c in chains if set(c.steps[0].target.regions) == blocked]
    if len(released) == 1 and len(revisit) == 1 and items.index(released[0]) < items.index(revisit[0]):
        first, second = released[0], revisit[0]
        first.steps.extend(second.steps)
        first.guard = avoid.target
        first.words.extend([avoid.words, *second.words])
        items.remove(second)
        items.remove(avoid)


def _follow_each(items: list[Item], chains: list[Chain]) -> None:
    """'Within 2 s of observing, reach a transmitter; every spot must be observed': a visit after 'any
    spot' goes after each spot that is asked for, as when the spots come first (:meth:`_follow_earlier`)."""
    for chain in chains:
        first = chain.steps[0]
        if chain not in items or chain.guard is not None or len(chain.steps) < 2 or first.target.mode != "any" \
                or not _free(first) or first.dwell:
            continue
        visits = [c for c in chains if c is not chain and c in items and len(c.steps) == 1 and c.guard is None
                  and (c.crew == chain.crew or chain.crew == Crew("every") and c.crew == Crew("some"))
                  and not c.steps[0].dwell  # 'every ingredient within 5 s' keeps its deadline
                  and c.steps[0].target.mode == "all" and set(c.steps[0].target.regions) <= set(first.target.regions)]
        if {name for c in visits for name in c.steps[0].target.regions} == set(first.target.regions):
            for visit in visits:  # each of them, or one chain for all: composed one per region
                visit.steps.extend(chain.steps[1:])
                visit.words.extend(chain.words)
            items.remove(chain)


def _timed_once(items: list[Item], chains: list[Chain]) -> None:
    """'The robot that gathers each ingredient returns ..., and every ingredient is gathered within 5 s':
    a single timed visit of the places a chain starts with is that chain's first visit, timed."""
    for timed in chains:
        step = timed.steps[0]
        if timed not in items or len(timed.steps) != 1 or timed.guard is not None or not step.window.is_bounded \
                or step.dwell or step.absolute:
            continue
        for chain in chains:
            if chain is not timed and chain in items and chain.guard is None and chain.crew == timed.crew \
                    and len(chain.steps) > 1 and _free(chain.steps[0]) and not chain.steps[0].dwell \
                    and _same_places(chain.steps[0].target, step.target):
                chain.steps[0] = replace(chain.steps[0], window=step.window)
                chain.words.extend(timed.words)
                items.remove(timed)
                break


def _implied(chain: Chain, other: Chain) -> bool:
    """Whether ``other`` already asks for everything ``chain`` does (not B until (A and F C) asks for
    not B until A)."""
    if chain.guard is not None:
        return chain.crew == other.crew and other.guard is not None and len(chain.steps) == 1 \
            and set(other.guard.regions) == set(chain.guard.regions) and other.steps[0] == chain.steps[0]
    if chain.crew != other.crew:
        return False
    if chain.steps == other.steps or _looser(chain, other):
        return True
    first = chain.steps[0]
    if len(chain.steps) > 1 and first.target.mode == "any" and len(first.target.regions) > 1 and _free(first) \
            and not first.dwell and other.guard is None and other.steps[1:] == chain.steps[1:] \
            and other.steps[0].window == first.window and not other.steps[0].dwell \
            and set(other.steps[0].target.regions) <= set(first.target.regions) and other.steps[0].target.mode == "all":
        return True  # F((A | B) & F C) beside F(A & F C)
    only = chain.steps[0]
    return len(chain.steps) == 1 and _free(only) and only.dwell == 0 and any(
        _same_places(step.target, only.target) for step in other.steps)


def _restates_pair(earlier: list[Step], step: Step, event: Step) -> bool:
    """Whether 'B after A' (``step`` after ``event``), untimed, only says again a visit of A right before
    a visit of B that the route already makes."""
    return _free(step) and not step.dwell and _free(event) and not event.dwell and any(
        _same_places(a.target, event.target) and _same_places(b.target, step.target)
        for a, b in zip(earlier, earlier[1:]))


def _looser(chain: Chain, other: Chain) -> bool:
    """'The kitchen first, and you've got 10 s to get there; the dining room after' said as two routes:
    the same visits, where each of ``chain``'s windows is ``other``'s or none (F[0,10] phi implies F phi)."""
    return other.guard is None and len(chain.steps) == len(other.steps) and all(
        _same_places(a.target, b.target) and a.target.mode == b.target.mode and a.dwell == b.dwell
        and (a.window == b.window and a.absolute == b.absolute or (_free(a) and (k == 0 or not b.absolute)))
        for k, (a, b) in enumerate(zip(chain.steps, other.steps)))  # a first window is from the start either way


def _covered(chain: Chain, others: list[Chain]) -> bool:
    """'Collect all the keys' beside 'each door only after its key': every key is a visit that the
    guards already ask for (an until needs its release), so the lone visit of them all adds nothing."""
    only = chain.steps[0]
    if chain.guard is not None or len(chain.steps) != 1 or not _free(only) or only.dwell or only.target.mode != "all":
        return False
    made = {step.target.regions[0] for other in others if other.crew == chain.crew for step in other.steps
            if len(step.target.regions) == 1}
    return len(only.target.regions) > 1 and set(only.target.regions) <= made


def _made_by_named(chain: Chain, others: list[Chain]) -> bool:
    """'Send robot 1 to goal 1 and robot 2 to goal 2' beside 'goals 1 and 2 each reached by some
    robot': a lone visit by some robot of places that named robots already visit adds nothing; nor
    does a route by some robot that a named robot makes step for step."""
    if chain.crew == Crew("some") and chain.guard is None and any(
            other.crew is not None and other.crew.kind == "named" and other.guard is None and _same_route(chain, other)
            for other in others):
        return True
    only = chain.steps[0]
    if chain.crew != Crew("some") or chain.guard is not None or len(chain.steps) != 1 or not _free(only) \
            or only.dwell or (only.target.mode != "all" and len(only.target.regions) > 1):
        return False
    made = {step.target.regions[0] for other in others if other.crew is not None and other.crew.kind == "named"
            for step in other.steps if len(step.target.regions) == 1 and step.target.mode == "all"}
    return set(only.target.regions) <= made


def _same_route(chain: Chain, other: Chain) -> bool:
    """Whether two chains make the same visits, places, windows and stays, step for step."""
    return len(chain.steps) == len(other.steps) and all(
        _same_places(a.target, b.target) and a.target.mode == b.target.mode and a.window == b.window
        and a.dwell == b.dwell and a.absolute == b.absolute for a, b in zip(chain.steps, other.steps))


def _recurs(chain: Chain, recur: Recur) -> bool:
    """'Keep the rovers charged (a charger every 4 s)': a lone visit of the places that the same robots
    (or every robot, for a visit by some robot) come back to every N seconds is already made (G F[0,N]
    implies F)."""
    only = chain.steps[0]
    some_of_every = (chain.crew is None or chain.crew.kind == "some") and recur.crew is not None \
        and recur.crew.kind == "every"
    return chain.guard is None and len(chain.steps) == 1 and _free(only) and not only.dwell \
        and (chain.crew == recur.crew or some_of_every) and _same_places(only.target, recur.target)


def _same_places(a: Target, b: Target) -> bool:
    return (a.mode, a.k, set(a.regions)) == (b.mode, b.k, set(b.regions))


def _ordinal_of(clause: Clause) -> int | None:
    return next((int(t[4:]) for t in clause.tails if t.startswith("ord:")), None)


def _ranks(sentence: list[tuple[int, Clause]]) -> dict[int, float]:
    """The rank of each clause of a sentence that carries an ordinal ('last', 'second'), and of a clause
    said 'before that' or 'after that' right after a ranked one (just before or after it: 'the bedroom
    last, the living room before that')."""
    ranks: dict[int, float] = {}
    for k, clause in sentence:
        said = clause.tails & {"beforehand", "then"}
        if (number := _ordinal_of(clause)) is not None:
            ranks[k] = number
        elif (previous := ranks.get(k - 1)) is not None and clause.link is None and len(said) == 1:
            ranks[k] = previous + (-0.5 if said == {"beforehand"} else 0.5)
    return ranks


def _by_ordinals(clauses: list[Clause]) -> list[Clause]:
    """'Visit the green room last, the larger blue room second and the smaller one first': the clauses
    of a sentence that each carry an ordinal are visited in the order of their ordinals."""
    out = list(clauses)
    for sentence in {c.sentence for c in clauses}:
        ranks = _ranks([(k, c) for k, c in enumerate(out) if c.sentence == sentence])
        ranked = [(k, c) for k, c in enumerate(out) if k in ranks]
        numbers = [ranks[k] for k, _ in ranked]
        if len(ranked) < 2 or numbers == sorted(numbers) or len(set(numbers)) < len(numbers) or any(
                c.negated or c.action not in {"visit", "stay", None} or c.link is not None for _, c in ranked):
            continue
        in_order = [c for _, (_, c) in sorted(zip(numbers, ranked), key=lambda pair: pair[0])]
        for n, ((k, _), clause) in enumerate(zip(ranked, in_order)):
            tails = clause.tails - {"then", "finally", "first", "beforehand"}
            out[k] = replace(clause, tails=tails if n == 0 else tails | {"then"})
    return out


def _after_first(clauses: list[Clause]) -> list[Clause]:
    """'Visit the kitchen first, and the bedroom': the visit right after one marked first, in its
    sentence, said with no link of its own, comes after it."""
    out = list(clauses)
    for k in range(1, len(out)):
        first, clause = out[k - 1], out[k]
        if (first.link == "first" or "first" in first.tails) and _plain_visit(first) and _plain_visit(clause) \
                and clause.link is None and not clause.tails & (_THEN | {"first", "finally"}) \
                and clause.sentence == first.sentence and clause.crew == first.crew and _ordinal_of(clause) is None \
                and not set(first.target.regions) & set(clause.target.regions):  # type: ignore[union-attr]
            out[k] = replace(clause, link="then")
    return out


def _plain_visit(clause: Clause) -> bool:
    """A visit or stay of places named in the clause itself (no pronoun, pairing or guard), not negated."""
    return clause.target is not None and not clause.negated and clause.action in {"visit", "stay", None} \
        and not any(t.kind in {Kind.PRONOUN, Kind.PAIR} for t in clause.tokens) and clause.deadline is None


def _ordered_lists(clauses: list[Clause]) -> list[Clause]:
    """'the tiny blue room, the huge blue room and finally the green room' / '..., in that order':
    a listed target becomes one visit per item, each after the one before."""
    out: list[Clause] = []
    for k, clause in enumerate(clauses):
        following = clauses[k + 1] if k + 1 < len(clauses) else None
        target = clause.target
        if clause.in_order and target is not None and not target.listed and target.mode == "all" \
                and len(target.regions) > 1:
            raise AssemblyError(f"'{clause.words}': 'in that order' follows no order; name the places one by one")
        ordered = any(c.in_order and c.sentence == clause.sentence for c in clauses) or (
            following is not None and following.sentence == clause.sentence and (
                following.link == "finally" or _closes_list_with_then(clause, following))) or (
            following is not None and _order_alone(following))
        if _order_alone(clause) and not any(_listed_visit(c) or (c.tails | {c.link}) & (_THEN | {"first"})
                                            for c in clauses if abs(c.sentence - clause.sentence) <= 1):
            raise AssemblyError(f"'{clause.words}': the order it keeps is not a list said before it; "
                                "say 'then' between the visits")
        if not _listed_visit(clause) or not ordered:
            out.append(clause)
            continue
        for n, item in enumerate(_list_items(target)):
            out.append(replace(clause, target=item, link=clause.link if n == 0 else "then",
                               deadline=clause.deadline if n == 0 else None))
    return out


def _listed_visit(clause: Clause) -> bool:
    target = clause.target
    return target is not None and target.listed and not clause.negated and clause.action in {"visit", None}


def _order_alone(clause: Clause) -> bool:
    """'Kitchen, bedroom, gym. Strictly that sequence.': an order said in a clause of its own, about the list
    before it (or the steps right after it: 'in this order: first, A; second, B')."""
    return clause.in_order and clause.target is None and clause.verb is None


def _closes_list_with_then(clause: Clause, following: Clause) -> bool:
    """'the gym, the kitchen and then the bedroom', 'gym, kitchen, then bedroom': a list of at least two
    items said with commas whose last item comes with 'and then', or with 'then' after a list of commas
    only, is a sequence (as with 'and finally'); 'the gym and the kitchen, then the bedroom' keeps the
    two first in any order."""
    target = clause.target
    if target is None or not target.listed or len(_list_items(target)) < 2 or following.link != "then":
        return False
    if any(t.kind is Kind.PRONOUN for t in clause.tokens):
        return False  # 'for each of A, B and C, some rover visits it and then ...': the list is not said here
    if following.crew is not None or any(t.is_(Kind.QUANT, "all") and t.text.startswith("each") for t in clause.tokens):
        return False  # 'A and B are each observed by some rover, and then that rover ...': each goes on alone
    commas_only = " and " not in f" {clause.words} " and "," in clause.words
    return following.words.startswith("and then ") or (following.words.startswith("then ") and commas_only)


def _list_items(target: Target) -> list[Target]:
    """The items of a listed target, nested lists flattened ('the kitchen, the gym and the bedroom')."""
    items: list[Target] = []
    for part in target.parts:
        if isinstance(part, Target) and part.listed and part.mode == "all":
            items.extend(_list_items(part))
        else:
            items.append(part if isinstance(part, Target) else Target.of([part], "all", part))
    return items


def _says_that_robot(clause: Clause) -> bool:
    """Whether the clause's robot is 'that robot' / 'this rover': one said before it."""
    tokens = clause.tokens
    return clause.crew is not None and clause.crew.kind == "same" and any(
        t.kind is Kind.DET and t.text in {"that", "this"} and k + 1 < len(tokens) and tokens[k + 1].kind is Kind.AGENT
        for k, t in enumerate(tokens))


def _overlaps(a: Target, b: Target) -> bool:
    """Whether one target's regions contain the other's."""
    one, other = set(a.regions), set(b.regions)
    return one <= other or other <= one


def _attach_modifiers(clauses: list[Clause]) -> list[Clause]:
    """'Within ten seconds, get to the kitchen' / 'rush to the kitchen (10 seconds max)'."""
    out: list[Clause] = []
    waiting: Clause | None = None

    def following_in_sentence(clause: Clause) -> bool:
        """'..., and, no more than 2 s later, reach ...': the times are for the clause that follows."""
        k = clauses.index(clause)
        return k + 1 < len(clauses) and clauses[k + 1].sentence == clause.sentence

    for clause in clauses:
        if clause.is_modifier_only and clause.optional:
            raise AssemblyError(f"'{clause.words}': a time that need not hold bounds nothing; say what must happen by when")
        if _about_the_place_before(clause, out[-1] if out else None):
            _give(replace(clause, link=None), out[-1])  # type: ignore[index]
            continue
        if clause.is_modifier_only:
            if out and out[-1].sentence == clause.sentence and waiting is None and not (
                    clause.tails & _THEN and following_in_sentence(clause)):
                _give(clause, out[-1])
            else:
                waiting = clause
            continue
        if waiting is not None:
            _give(waiting, clause)
            waiting = None
        out.append(clause)
    if waiting is not None and out:
        _give(waiting, out[-1])
    return out


def _about_the_place_before(clause: Clause, before: Clause | None) -> bool:
    """'Go to the kitchen, which you must reach within 10 s, ...': a relative clause that only says
    when to reach the place just named is a modifier of its clause."""
    return "relative" in clause.tails and clause.target is None and before is not None \
        and before.sentence == clause.sentence and before.target is not None and clause.action == "visit" \
        and clause.verb is not None and clause.verb.concept is None and not clause.verb.follow_up \
        and clause.crew is None and not clause.negated and clause.duration is None and (
            clause.deadline is not None and before.deadline is None)


def _give(modifier: Clause, host: Clause) -> None:
    host.link = host.link or modifier.link or ("then" if modifier.tails & _THEN else None)
    host.deadline = host.deadline or modifier.deadline
    host.duration = host.duration if host.duration is not None else modifier.duration
    host.period = host.period if host.period is not None else modifier.period
    host.at_end = host.at_end or modifier.at_end
    host.always = host.always or modifier.always
    host.for_good = host.for_good or modifier.for_good  # 'every goal occupied, permanently'


def assemble(clauses: list[Clause], scene: Scene) -> list[Item]:
    """The task the clauses describe, as chains, avoidances and recurring visits."""
    return _Assembler(scene).run(clauses)
