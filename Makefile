# One environment (.venv, Python 3.11, numpy < 2 for bpy) holds everything: every extra and the tests.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install demo test faults figures openapi wheel sizes clean

$(STAMP): pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q -c constraints.txt -e '.[torch,service,deposition,test]'
	$(BIN)/python -m pip install -q -e clients/python
	touch $(STAMP)

install: $(STAMP)

## Generate 64 grains with the shipped model on the embedded default and print their statistics.
demo: install
	$(BIN)/sandgen generate --n 64 --seed 0 --out out/demo
	$(BIN)/sandgen stats out/demo

## The whole test suite (what CI runs), on two workers: each module runs whole on one (tests/conftest.py).
test: install
	$(BIN)/python -m pytest -q -n 2 --dist loadgroup --timeout=1800 tests

## Access, bad-input, schemathesis and fault-injection tests; writes out/reliability.json (README figures).
faults: install
	rm -rf out/reliability
	$(BIN)/python -m pytest -q -p no:cacheprovider tests/security tests/fuzz tests/faults; status=$$?; \
	$(BIN)/sandgen bench reliability --out out/reliability.json && exit $$status

## The README's cheap figures (minutes): the stand-in's tables, its comparison with real Ottawa sand, the
## chance figures of a decoded ideal generator and the minimum-sphere timing; JSON under out/figures/.
FIGURES := out/figures
figures: install
	mkdir -p $(FIGURES)
	$(BIN)/sandgen synth --n 1542 --seed 0 --out $(FIGURES)/synth --json > $(FIGURES)/synth.json
	$(BIN)/sandgen stats $(FIGURES)/synth --json > $(FIGURES)/synth_stats.json
	$(BIN)/sandgen compare $(FIGURES)/synth --real ottawa --json > $(FIGURES)/synth_vs_ottawa.json
	$(BIN)/sandgen synth --n 1542 --seed 0 --calibration paper --out $(FIGURES)/f50-paper --json > /dev/null
	for s in 0 0.015 0.032; do $(BIN)/python scripts/experiments/decoded_ideal_generator.py \
	  --reference $(FIGURES)/f50-paper --noise $$s --draws 1000 --json > $(FIGURES)/decoded_ideal_generator_$$s.json; done
	$(BIN)/python scripts/experiments/min_sphere_speed.py --n 300 --rounds 3 --json > $(FIGURES)/min_sphere_speed.json

openapi: install
	$(BIN)/python -m services.api.openapi_dump openapi.json

## The sdist and the wheel (shipped model, migrations and reference data inside) in dist/.
wheel: install
	$(BIN)/python -m build --no-isolation --outdir dist .

## Size and install time of a fresh environment of each extra (README figures).
sizes: install
	$(BIN)/python scripts/wheel_env.py sizes

clean:
	rm -rf $(VENV) out dist .pytest_cache
