# footbridge-crowd: `make serve` builds and serves the calculator, `make test` runs every test.
SHELL := /bin/bash
PORT ?= 8080
CARGO ?= cargo

.PHONY: all serve test test-native build cli bench fmt lint clean

all: cli

## The native command line, release build: target/release/footbridge
cli:
	$(CARGO) build --release --bin footbridge

## Builds and serves the calculator (until the browser page lands: builds the CLI and shows its use)
serve: cli
	@echo "footbridge CLI built: target/release/footbridge"
	@echo "try: target/release/footbridge assess examples/de-gasperi.json"
	@./target/release/footbridge --help

## Every test: unit, integration, CLI, property tests
test: test-native

test-native:
	$(CARGO) test --release

## Benchmarks (criterion); figures recorded in the README
bench:
	$(CARGO) bench --bench assess
	$(CARGO) bench --bench timedomain
	$(CARGO) bench --bench crowd

fmt:
	$(CARGO) fmt --all

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --all-targets --release -- -D warnings

clean:
	$(CARGO) clean
