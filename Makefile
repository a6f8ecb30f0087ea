# Olley build. Two commands for users: `make serve` and `make test` (see README.md).
# Every target first runs tools/install.sh, which installs only what is missing.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := serve

NIGHTLY  := $(shell cat tools/nightly-version)
WASM     := wasm32-unknown-unknown
PORT     ?= 8080
# threads flavour: atomics + bulk memory for every crate (std rebuilt with them), an explicit
# maximum memory (1 GiB; shared memories must declare one). +mutable-globals is already in the
# target's defaults. The final link must also make the memory shared and imported and export
# the TLS symbols wasm-bindgen's thread support needs; current nightlies no longer do that on
# their own, so those args go to the olley-wasm link only (`cargo rustc -- ...`).
THREADS_RUSTFLAGS := -C target-feature=+atomics,+bulk-memory -C link-arg=--max-memory=1073741824
THREADS_LINK := --shared-memory --import-memory --export=__wasm_init_tls --export=__tls_size \
                --export=__tls_align --export=__tls_base
export CHROMEDRIVER ?= /usr/bin/chromedriver
# binaryen's wasm-opt (npm, pinned in web/package-lock.json): ~30% smaller wasm, speed unchanged
# within noise (docs/build.md). `make dist WASM_OPT=` skips it.
WASM_OPT ?= web/node_modules/.bin/wasm-opt
WASM_OPT_FLAGS := -O3 --enable-threads --enable-bulk-memory --enable-nontrapping-float-to-int \
                  --enable-sign-ext --enable-mutable-globals --enable-multivalue --enable-reference-types

.PHONY: types fuzz lint serve test dist bench bench-cargo bench-wasm install wasm wasm-single wasm-threads site test-native test-wasm test-e2e test-python clean

install:
	@bash tools/install.sh

## dist: both wasm flavours and the site, complete static site in dist/
dist: install
	@$(MAKE) --no-print-directory wasm site

wasm: wasm-single wasm-threads

wasm-single:
	cargo build -p olley-wasm --target $(WASM) --release
	wasm-bindgen --target web --out-dir build/pkg/single target/$(WASM)/release/olley_wasm.wasm
	$(if $(WASM_OPT),$(WASM_OPT) $(WASM_OPT_FLAGS) build/pkg/single/olley_wasm_bg.wasm -o build/pkg/single/olley_wasm_bg.wasm)

wasm-threads:
	RUSTFLAGS='$(THREADS_RUSTFLAGS)' cargo +$(NIGHTLY) rustc -Z build-std=panic_abort,std \
	  -p olley-wasm --lib --features threads --target $(WASM) --release --target-dir target/threads \
	  -- $(foreach a,$(THREADS_LINK),-C link-arg=$(a))
	wasm-bindgen --target web --out-dir build/pkg/threads target/threads/$(WASM)/release/olley_wasm.wasm
	$(if $(WASM_OPT),$(WASM_OPT) $(WASM_OPT_FLAGS) build/pkg/threads/olley_wasm_bg.wasm -o build/pkg/threads/olley_wasm_bg.wasm)

site:
	cargo test --quiet -p olley-wasm --lib ts_types
	cd web && npx tsc --noEmit && npx vite build --logLevel warn
	mkdir -p dist/pkg && rm -rf dist/pkg/* && cp -r build/pkg/single build/pkg/threads dist/pkg/
	find dist/pkg -name '*.d.ts' -delete
	node tools/precache.mjs dist

## serve: build everything and serve dist/ with COOP/COEP on http://127.0.0.1:$(PORT)
serve: dist
	node tools/serve.mjs --root dist --port $(PORT)

## types: web/src/generated/types.ts from the Rust types (crate/wasm/src/ts_types.rs); the same
## test without OLLEY_WRITE_TYPES (part of `cargo test --workspace`) fails when the file is stale
types:
	OLLEY_WRITE_TYPES=1 cargo test -p olley-wasm --lib ts_types

## lint: rustfmt, clippy and rustdoc with warnings as errors, biome (format + lint) for the TypeScript
lint: install
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS='-D warnings' cargo doc --no-deps --workspace --quiet
	web/node_modules/.bin/biome check .

## test: lint, native tests, olley-core on wasm32 in headless Chromium, Playwright against dist/,
## the Python package (test-python)
test: dist
	@$(MAKE) --no-print-directory lint test-native test-wasm test-e2e test-python fuzz

test-native:
	cargo test --workspace

## fuzz: each coverage-guided parser target (fuzz/) for FUZZ_SECONDS, seeded from fuzz/corpus;
## new inputs go to fuzz/target/corpus, so the committed corpus only changes by hand
FUZZ_SECONDS ?= 30
FUZZ_TARGETS := study_file vehicle_file checkpoint tir
fuzz: install
	cd fuzz && for t in $(FUZZ_TARGETS); do \
	  mkdir -p target/corpus/$$t && \
	  cargo +$(NIGHTLY) fuzz run $$t target/corpus/$$t corpus/$$t -- \
	    -max_total_time=$(FUZZ_SECONDS) -max_len=1048576 -rss_limit_mb=2048 -timeout=10 || exit 1; \
	done

# olley-core's tests as wasm32 in headless Chromium (single flavour: no atomics). No debuginfo:
# it only slows the wasm link and wasm-bindgen (panic messages keep file:line without it).
test-wasm:
	WASM_BINDGEN_USE_BROWSER=1 WASM_BINDGEN_TEST_TIMEOUT=600 CARGO_PROFILE_TEST_DEBUG=false \
	  cargo test -p olley-core --target $(WASM)

test-e2e:
	cd tests && node --test --test-concurrency=1 ./*.spec.mjs

## test-python: the `olley` wheel (abi3, maturin) into .venv, then pytest on it: local Ray and
## Dask clusters are started by the tests; the release CLI is the reference they compare with
VENV := .venv
test-python: install
	cargo build -p olley-cli --release
	rm -rf build/wheels
	$(VENV)/bin/maturin build --release --out build/wheels -i $(VENV)/bin/python
	$(VENV)/bin/python -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps build/wheels/olley-*.whl
	$(VENV)/bin/python -m pytest -q tests/python

## bench: every performance ratio (study vs its evaluations, time mode vs CommonRoad per simulated
## second, wasm vs native, browser vs CLI study), sides alternated, into docs/benchmarks.md § Report
BENCH_ROUNDS ?= 3
bench: dist
	cargo build --release -p olley-cli
	cargo build --release -p olley-core --example study_overhead --example sim_second --example bench_native
	bash tools/bench.sh $(BENCH_ROUNDS)

## bench-cargo: every `cargo bench` target in the workspace
bench-cargo: install
	cargo bench --workspace

## bench-wasm: one evaluation (linear, time) native vs wasm32 in headless Chromium, and the
## bit-for-bit comparison of their results (docs/benchmarks.md)
bench-wasm: install
	@$(MAKE) --no-print-directory wasm-single
	cargo build --release -p olley-core --example bench_native
	node tools/bench-wasm.mjs

clean:
	rm -rf dist build target/threads
