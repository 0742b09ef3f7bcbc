"""Bond-graph components of the nonlinear plant (thesis chapter 5, sections 6.1-6.9).

Each component is a small compiled function that takes the efforts/flows it receives from its
neighbours (force/velocity, pressure/flow) and returns the efforts/flows it sends back, plus
the power it dissipates where that is not obvious, so that a component can be replaced without
touching the others. :mod:`sim.plant` connects them into the one right-hand side.
"""
