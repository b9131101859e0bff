"""The Python client installs with pip into a virtual environment that sees Debian's grpcio,
protobuf and numpy, offline, and works from there.

    pip_install.py <build>/client/python

Copies the build tree's package to a temporary directory, makes
`python3 -m venv --system-site-packages`, runs
`pip install --no-build-isolation --no-index` on the copy, then, without
PYTHONPATH, checks that `import ralign` finds the installed package and runs
test_client.py with the environment's python. Exit 0 when all of it works, 1
when something fails, 77 when this python3 cannot make a virtual environment
with pip (Debian: python3-venv).
"""

import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def run(argv, **kwargs):
    print("+", " ".join(argv), flush=True)
    return subprocess.run(argv, check=True, **kwargs)


def main():
    package = os.path.abspath(sys.argv[1])
    try:
        import ensurepip  # noqa: F401
        import venv  # noqa: F401
    except ImportError as e:
        print(f"skipped: {e} (Debian: python3-venv)")
        return 77
    with tempfile.TemporaryDirectory(prefix="ralign_pip_") as tmp:
        source = os.path.join(tmp, "source")
        os.makedirs(source)
        for name in ("pyproject.toml", "README.md"):
            shutil.copy(os.path.join(package, name), source)
        shutil.copytree(os.path.join(package, "ralign"), os.path.join(source, "ralign"),
                        ignore=shutil.ignore_patterns("__pycache__"))
        env_dir = os.path.join(tmp, "venv")
        run([sys.executable, "-m", "venv", "--system-site-packages", env_dir])
        python = os.path.join(env_dir, "bin", "python")
        run([python, "-m", "pip", "install", "--quiet", "--no-build-isolation", "--no-index", source])

        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        found = run([python, "-c", "import ralign, ralign.v1.ralign_pb2; print(ralign.__file__, ralign.__version__)"],
                    env=env, cwd=tmp, capture_output=True, text=True).stdout.split()
        print("import ralign:", *found)
        if not found[0].startswith(env_dir):
            print(f"FAILED: ralign came from {found[0]}, not from the environment {env_dir}")
            return 1
        env["PYTHONPATH"] = HERE  # support.py and the tests; ralign from the environment
        run([python, os.path.join(HERE, "run.py"), "test_client"], env=env, cwd=tmp)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except subprocess.CalledProcessError as e:
        print(f"FAILED: {' '.join(e.cmd)} exited with {e.returncode}")
        if e.stdout or e.stderr:
            print(e.stdout or "", e.stderr or "")
        sys.exit(1)
