# pre-commit install   (then every commit runs these; `pre-commit run --all-files` runs them by hand)
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: ruff check --force-exclude
        language: system
        types: [python]
      - id: import-contracts
        name: import layers (import-linter contracts of pyproject.toml)
        entry: lint-imports
        language: system
        pass_filenames: false
        types: [python]
      - id: kernels-current
        name: generated kernels are current (hapticsym kernels --check)
        entry: hapticsym kernels --check
        language: system
        pass_filenames: false
        files: ^(derivations|numeric)/
