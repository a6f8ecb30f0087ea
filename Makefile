# Placeholder; the foundation work replaces it with serve / test / dist / bench.
.PHONY: test
test:
	cargo test --workspace
