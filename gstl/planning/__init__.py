"""Planning: the domain theory as facts, the proposer (clingo), the verifier (pySMT, PySAT)."""
