# footbridge-crowd: `make serve` builds and serves the calculator, `make test` runs every test.
# Every target installs the tools it lacks (a fresh machine has only Rust, Node.js and Python).
SHELL := /bin/bash
PORT ?= 8080
CARGO ?= cargo
WASM_TARGET := wasm32-unknown-unknown
WASM_BINDGEN_VERSION := 0.2.130
CHROMIUM ?= /usr/bin/chromium
CHROMEDRIVER ?= /usr/bin/chromedriver
# cargo-installed tools and npm's binaryen (its wasm-opt handles table.fill; Debian's does not)
export PATH := $(HOME)/.cargo/bin:$(CURDIR)/node_modules/.bin:$(PATH)
# Where cargo puts what it builds: $(CARGO_TARGET_DIR) when set, else the target_directory of
# `cargo metadata` (target/ unless cargo's configuration says otherwise); asked only when used
TARGET_DIR = $(or $(CARGO_TARGET_DIR),$(shell $(CARGO) metadata --format-version 1 --no-deps \
	| python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])'))
FOOTBRIDGE = $(TARGET_DIR)/release/footbridge

.PHONY: all serve site test test-native test-js test-wasm test-wasm-node test-wasm-chrome test-wasm-worker test-e2e \
	bench bench-wasm bench-web fixtures fuzz screenshot cli tools-wasm tools-chromium fmt lint clean

all: cli

## The native command line, release build: $(TARGET_DIR)/release/footbridge (the e2e finds it there too)
cli:
	$(CARGO) build --release --bin footbridge

## Builds the calculator into site/ and serves it on http://127.0.0.1:$(PORT)/
serve: site
	@echo ""
	@echo "footbridge calculator: http://127.0.0.1:$(PORT)/   (Ctrl-C stops it; site/ is a static folder)"
	@cd site && exec python3 -m http.server $(PORT) --bind 127.0.0.1

## The self-contained static site: www/ + pkg/ (the full wasm core, for the simulation workers)
## + pkg-page/ (the lean core of the page's main thread) + vendored uPlot + the manifest's icons
## + the validation cases (tests/cases/ as site/cases/, listed by site/cases/index.json), stamped
## with its build id (site/build.json and the service worker's cache name: docs/deployment.md)
site: pkg/footbridge_crowd_bg.wasm pkg-page/footbridge_crowd_bg.wasm pkg/embed/footbridge-calculator.js node_modules/.package-lock.json
	rm -rf site
	mkdir -p site/pkg site/pkg-page site/vendor
	cp -r www/. site/
	cp pkg/footbridge_crowd.js pkg/footbridge_crowd_bg.wasm site/pkg/
	cp pkg-page/footbridge_crowd.js pkg-page/footbridge_crowd_bg.wasm site/pkg-page/
	cp node_modules/uplot/dist/uPlot.esm.js node_modules/uplot/dist/uPlot.min.css node_modules/uplot/LICENSE site/vendor/
	mkdir -p site/cases
	cp tests/cases/*.json site/cases/
	cd tests/cases && python3 -c 'import glob, json; print(json.dumps({"cases": sorted(glob.glob("*.json"))}))' > ../../site/cases/index.json
	node scripts/site-icons.mjs site/icons
	node scripts/site-build.mjs site
	@echo "site/ assembled: $$(du -sh site | cut -f1)"

# wasm-opt after wasm-pack: -O1 for the workers' core (the crowd engine runs 16 % slower in V8
# after -O2, -O3, -O4 or -Oz, measured), -O3 for the page's (smallest, no crowd engine)
WASM_OPT_FEATURES := --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
	--enable-mutable-globals --enable-reference-types --enable-multivalue

# wasm-pack's build; cargo decides what is stale, so this runs whenever a source is newer
pkg/footbridge_crowd_bg.wasm: $(shell find src -name '*.rs') Cargo.toml Cargo.lock | tools-wasm node_modules/.package-lock.json
	wasm-pack build --target web --release
	wasm-opt -O1 $(WASM_OPT_FEATURES) $@ -o $@

# the npm package around it: pkg-config/ applied (wasm-pack rewrites pkg/package.json) and the
# embeddable element with the page's modules it imports (pkg/embed/)
pkg/embed/footbridge-calculator.js: pkg/footbridge_crowd_bg.wasm pkg-config/package.json pkg-config/README.md \
		scripts/apply-pkg-config.mjs $(shell find www -name '*.js' -o -name '*.css') node_modules/.package-lock.json
	node scripts/apply-pkg-config.mjs pkg

# the page's main thread: the same core without `simulate_run` (feature simulate-run), so without
# the crowd and time-domain engines; built after pkg/ (they share cargo's output file)
pkg-page/footbridge_crowd_bg.wasm: pkg/footbridge_crowd_bg.wasm
	wasm-pack build --target web --release --no-pack --out-dir pkg-page -- --no-default-features
	wasm-opt -O3 $(WASM_OPT_FEATURES) $@ -o $@

## npm packages, exactly as package-lock.json pins them
node_modules/.package-lock.json: package.json package-lock.json
	npm ci --no-audit --no-fund
	@touch $@

## The wasm target, wasm-bindgen-cli $(WASM_BINDGEN_VERSION) and wasm-pack; each skipped when present
tools-wasm:
	@rustup target list --installed | grep -qx $(WASM_TARGET) || rustup target add $(WASM_TARGET)
	@wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $(WASM_BINDGEN_VERSION)" \
		|| $(CARGO) install wasm-bindgen-cli --version $(WASM_BINDGEN_VERSION)
	@command -v wasm-pack >/dev/null || $(CARGO) install wasm-pack --locked

## Debian's Chromium and ChromeDriver for the browser tests; skipped when present
tools-chromium:
	@test -x $(CHROMIUM) && test -x $(CHROMEDRIVER) \
		|| (apt-get update && apt-get install -y --no-install-recommends chromium chromium-driver)

## Every test: native (unit, integration, CLI, property), the page's modules in Node, wasm in Node
## and Chromium, end to end
test: test-native test-js test-wasm test-e2e

# Property tests draw from a fixed seed so every run checks the same cases;
# `make test-native PROPTEST_RNG_SEED=$$RANDOM` explores new ones.
PROPTEST_RNG_SEED ?= 20261214
export PROPTEST_RNG_SEED

test-native:
	$(CARGO) test --profile ci

## The page's URL ⇄ state ⇄ input module (tests/js/) under Node's test runner, as site/ ships it,
## with the page's wasm core beside it
test-js: site
	node --test tests/js/

test-wasm: test-wasm-node test-wasm-chrome test-wasm-worker

## The wasm boundary (tests/web.rs) under wasm-bindgen-test in Node
test-wasm-node: tools-wasm
	CARGO=$(CARGO) scripts/test-wasm.sh node

## The same tests in headless Chromium (WASM_BINDGEN_USE_BROWSER=1; the script checks they ran there)
test-wasm-chrome: tools-wasm tools-chromium
	CARGO=$(CARGO) CHROMEDRIVER=$(CHROMEDRIVER) scripts/test-wasm.sh chrome

## One crowd run through the boundary inside a dedicated Web Worker (tests/web_worker.rs), against native
test-wasm-worker: tools-wasm tools-chromium
	CARGO=$(CARGO) CHROMEDRIVER=$(CHROMEDRIVER) scripts/test-wasm.sh worker

## The served page driven like a user (playwright-core, Debian Chromium), against the native CLI
test-e2e: site cli tools-chromium
	node --test e2e/

## Writes the native CLI's reports that tests/web.rs expects (tests/it/native_fixtures.rs checks them)
fixtures: cli
	"$(FOOTBRIDGE)" assess examples/de-gasperi.json > tests/fixtures/native/de-gasperi.assess.json
	"$(FOOTBRIDGE)" assess examples/ideal-footbridge.json > tests/fixtures/native/ideal-footbridge.assess.json
	"$(FOOTBRIDGE)" chart examples/de-gasperi.json --from 1 --to 5 --points 41 \
		> tests/fixtures/native/de-gasperi.chart-1-5-41.json

## Benchmarks (criterion and CPU-time tables); figures recorded in docs/benchmarks.md
bench:
	$(CARGO) bench --bench assess
	$(CARGO) bench --bench timedomain
	$(CARGO) bench --bench crowd

## The engine and crowd benchmarks inside wasm32, in Node (the wasm-to-native ratios)
bench-wasm: tools-wasm
	CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
		$(CARGO) bench --target $(WASM_TARGET) --bench timedomain
	CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
		$(CARGO) test --release --target $(WASM_TARGET) --bench crowd -- --nocapture

## The README's picture of the page: docs/screenshot.png
screenshot: site tools-chromium
	node e2e/screenshot.mjs

## Random documents through parse, assess, checked JSON and simulate's parser (not a test:
## ~10 min on 2 cores); FUZZ_DOCUMENTS and FUZZ_SEED choose how many and which
FUZZ_DOCUMENTS ?= 1000000
FUZZ_SEED ?= 1
fuzz:
	$(CARGO) run --release --example fuzz -- --documents $(FUZZ_DOCUMENTS) --seed $(FUZZ_SEED)

## Browser benchmarks on the served site (not a test): the calculator (a load's longest main-thread
## task and the result after an edit among them), then the Simulate panel's reduced Monte Carlo
## (~2 min); figures recorded in docs/benchmarks.md
bench-web: site tools-chromium
	node e2e/bench.mjs
	node e2e/bench-simulate.mjs

fmt:
	$(CARGO) fmt --all

lint: tools-wasm
	$(CARGO) fmt --all -- --check
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --no-deps
	$(CARGO) clippy --all-targets --release -- -D warnings
	$(CARGO) clippy --lib --tests --target $(WASM_TARGET) -- -D warnings
	$(CARGO) clippy --lib --target $(WASM_TARGET) --no-default-features -- -D warnings

clean:
	$(CARGO) clean
	rm -rf pkg pkg-page site
