# IANA: the two commands of the README, plus the pieces they are made of.
.PHONY: run test setup build clean

run:            ## set up (idempotent) and start the whole robot in the simulated office; UI on http://localhost:8080
	scripts/run.sh $(ARGS)

test:           ## set up (idempotent), build and run every test; closing line "N passed, N failed"
	scripts/test.sh

setup:          ## install Debian and PyPI packages only
	scripts/setup.sh --no-build

build:          ## set up and build the workspace
	scripts/setup.sh

clean:
	rm -rf build devel
