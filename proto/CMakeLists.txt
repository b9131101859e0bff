# ralign/v1 protocol (filled in by the service work).
