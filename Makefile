# The README's commands. Every target installs what is missing and builds first.
.PHONY: deps build test lint format demo bench clean

deps:
	@bash tools/install-deps.sh

build: deps
	@bash tools/build.sh

test:
	@bash tools/test.sh

lint: deps
	@bash tools/lint.sh

format:
	@git ls-files -co --exclude-standard -- 'cpp/*.cpp' 'cpp/*.hpp' | xargs clang-format -i

demo: build
	@bash tools/demo.sh

bench: build
	@bash tools/bench.sh

clean:
	rm -rf build
