"""Independent cross-checks of the core: the sympy derivation of (34) and the three-body model."""
