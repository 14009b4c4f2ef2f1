from cram_sfi.cli import main

raise SystemExit(main())
