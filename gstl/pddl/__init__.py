"""The PDDL bridge: ground STRIPS tasks into the fact schema, write theories back as PDDL, and
check plans with an external validator (unified-planning) on the original PDDL."""
