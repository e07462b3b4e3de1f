# Example GitHub Actions workflow: gate a pull request on pdbt's policy check and model checking,
# and upload the findings as SARIF so they show up as code-scanning annotations.
# Copy to .github/workflows/pdbt.yml in the repository that holds your mission.
name: pdbt
on:
  pull_request:
  push:
    branches: [main]

jobs:
  verify:
    runs-on: ubuntu-latest
    container: debian:12
    permissions:
      security-events: write   # for the SARIF upload
      contents: read
    steps:
      - uses: actions/checkout@v4
      - name: Install pdbt
        run: |
          apt-get update -qq && apt-get install -y -qq git ca-certificates
          git clone --depth 1 https://example.invalid/pdbt.git /opt/pdbt   # your pdbt mirror
          cd /opt/pdbt && bash scripts/setup.sh && cmake --preset default && cmake --build --preset default
          ln -s /opt/pdbt/build/pdbt /usr/local/bin/pdbt
      # pdbt-gate: the steps below are run locally by tests/ci/run_workflow_gate.sh
      - name: Check the policies
        run: |
          pdbt check specs/house_search/policies.policy --format sarif > pdbt-check.sarif
      - name: Upload policy findings
        if: always()
        uses: github/codeql-action/upload-sarif@v3
        with:
          sarif_file: pdbt-check.sarif
          category: pdbt-check
