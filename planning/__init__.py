"""Planning on product automata: transition systems, workspaces, plans and energy."""
