"""Which start values without ``fixed=true`` a Modelica tool would use as initial values.

In Modelica such a start value is a guess. Tools (Dymola, OpenModelica) use it as the initial
value only of a state that the fixed start values and initial equations leave undetermined:
they fix the start values of states when the initialisation is underdetermined. The netlist
engine does the same with the type's default start of every state it leaves free, so the
importer needs to know only whether the initial values of the netlist built without the
guesses are underdetermined, and which states are then free.
"""

from __future__ import annotations

from sra_aug.netlist.model import Netlist


def free_states(netlist: Netlist) -> tuple[set[str], bool]:
    """The names of the states the given initial values leave free (a state and the variables
    aliased to it by its start parameter), and whether there are more of them than initial
    equations that the given values of non-states impose on them."""
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.compile import compile_model

    st = compile_model(resolve(netlist)).structure
    free: set[str] = set()
    for i in st.init_free:
        state = st.states[i]
        free.add(state)
        free.add(st.start_params.get(state, state + ".start").removesuffix(".start"))
    return free, len(st.init_free) > len(st.init_names)
