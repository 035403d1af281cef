mode: everything
