"""assembly owners (the key that queued each assembly); idempotency keys

Revision ID: 0004
Revises: 0002
Create Date: 2026-12-18
"""

from alembic import op
import sqlalchemy as sa


revision = '0004'
down_revision = '0003'
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('assembly_owners',
    sa.Column('assembly_id', sa.String(length=36), nullable=False),
    sa.Column('api_key_id', sa.String(length=36), nullable=False),
    sa.ForeignKeyConstraint(['api_key_id'], ['api_keys.id'], ondelete='CASCADE'),
    sa.ForeignKeyConstraint(['assembly_id'], ['assemblies.id'], ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('assembly_id')
    )
    with op.batch_alter_table('assembly_owners', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_assembly_owners_api_key_id'), ['api_key_id'], unique=False)
    op.create_table('idempotency_keys',
    sa.Column('owner', sa.String(length=36), nullable=False),
    sa.Column('key', sa.String(length=255), nullable=False),
    sa.Column('fingerprint', sa.String(length=64), nullable=False),
    sa.Column('status_code', sa.Integer(), nullable=False),
    sa.Column('response', sa.JSON(), nullable=False),
    sa.Column('created_at', sa.DateTime(timezone=True), nullable=False),
    sa.PrimaryKeyConstraint('owner', 'key')
    )
    with op.batch_alter_table('idempotency_keys', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_idempotency_keys_created_at'), ['created_at'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('idempotency_keys', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_idempotency_keys_created_at'))
    op.drop_table('idempotency_keys')
    with op.batch_alter_table('assembly_owners', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_assembly_owners_api_key_id'))
    op.drop_table('assembly_owners')
