// Fixture for tests/layout/check_doc_citations.cmake: every citation below
// breaks the rule, so the check must fail on this directory.
// The reward of a transition is that of its next state (DESIGN.md, "The UAV scene").
// Its numbers are in docs/missing.md.
// And its section is (docs/present.md, "No such section").
